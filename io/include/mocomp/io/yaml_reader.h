#ifndef MOCOMP_IO_YAML_READER_H_
#define MOCOMP_IO_YAML_READER_H_

// Typed reads from yaml-cpp nodes with "FILE:LINE: problem" errors, and the writers of the same
// forms: the building blocks of every YAML format of mocomp (io, sim/config, calib/io).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Geometry>

#include "mocomp/core/check.h"
#include "mocomp/core/frames.h"
#include "mocomp/io/csv_reader.h"

namespace mocomp::io {

// Reads typed values from YAML nodes and names the file and line of every problem.
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    std::ostringstream os;
    os << name_;
    if (node.Mark().line >= 0) os << ":" << node.Mark().line + 1;
    os << ": " << what;
    throw std::invalid_argument(os.str());
  }

  // Fails on a key of `map` not in `allowed`.
  void OnlyKeys(const YAML::Node& map, const std::string& section,
                std::initializer_list<const char*> allowed) const {
    OnlyKeys(map, section, std::vector<std::string>(allowed.begin(), allowed.end()));
  }
  void OnlyKeys(const YAML::Node& map, const std::string& section,
                const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) Fail(map, section + " must be a map");
    std::set<std::string> ok(allowed.begin(), allowed.end());
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!ok.count(key)) {
        std::string list;
        for (const auto& k : ok) list += (list.empty() ? "" : ", ") + k;
        Fail(kv.first, "unknown key '" + key + "' in " + section + " (known: " + list + ")");
      }
    }
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(n, key + ": a number expected");
    }
    if (!std::isfinite(v)) Fail(n, key + ": a finite number expected");
    return v;
  }

  // Sets *out from map[key] when present, scaled by `scale`.
  void Get(const YAML::Node& map, const char* key, double* out, double scale = 1.0) const {
    if (const YAML::Node n = map[key]) *out = Number(n, key) * scale;
  }
  void Get(const YAML::Node& map, const char* key, bool* out) const {
    if (const YAML::Node n = map[key]) {
      try {
        *out = n.as<bool>();
      } catch (const YAML::Exception&) {
        Fail(n, std::string(key) + ": true or false expected");
      }
    }
  }
  void Get(const YAML::Node& map, const char* key, int* out) const {
    if (const YAML::Node n = map[key]) *out = Integer(n, key);
  }

  // An integer in [min, max].
  int Integer(const YAML::Node& n, const std::string& key, int min = -2147483647,
              int max = 2147483647) const {
    const double v = Number(n, key);
    if (v != std::floor(v) || v < min || v > max) {
      Fail(n, key + ": an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "] expected");
    }
    return static_cast<int>(v);
  }

  std::vector<double> Numbers(const YAML::Node& n, const std::string& key,
                              size_t expected = 0) const {
    if (!n.IsSequence()) Fail(n, key + ": a list of numbers expected");
    if (expected && n.size() != expected) {
      Fail(n, key + ": " + std::to_string(expected) + " numbers expected, " +
                  std::to_string(n.size()) + " found");
    }
    std::vector<double> v;
    for (const auto& e : n) v.push_back(Number(e, key));
    return v;
  }

  Eigen::Vector3d Vector3(const YAML::Node& n, const std::string& key) const {
    const auto v = Numbers(n, key, 3);
    return {v[0], v[1], v[2]};
  }

  Pose ReadPose(const YAML::Node& n, const std::string& key) const {
    OnlyKeys(n, key, {"translation", "rotation_xyzw"});
    if (!n["translation"] || !n["rotation_xyzw"]) {
      Fail(n, key + ": a pose is {translation: [x, y, z], rotation_xyzw: [x, y, z, w]}");
    }
    const auto q = Numbers(n["rotation_xyzw"], key + ".rotation_xyzw", 4);
    Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
    if (std::abs(quat.norm() - 1.0) > 1e-6) {
      Fail(n["rotation_xyzw"], key + ".rotation_xyzw: a unit quaternion expected (norm " +
                                   std::to_string(quat.norm()) + ")");
    }
    Pose T = Pose::Identity();
    T.linear() = quat.normalized().toRotationMatrix();
    T.translation() = Vector3(n["translation"], key + ".translation");
    return T;
  }

  // Reads the name at map[key], if any, into *out with parse(name, out); a name that parse
  // refuses fails with the names `expected`.
  template <class T, class Parse>
  void GetNamed(const YAML::Node& map, const char* key, Parse parse, const char* expected,
                T* out) const {
    if (const YAML::Node n = map[key]) {
      const std::string name = n.as<std::string>();
      if (!parse(name, out))
        Fail(n, std::string(key) + ": " + expected + " expected, not '" + name + "'");
    }
  }

  // A list of names read with parse, as GetNamed reads one; a name that parse refuses fails.
  template <class T, class Parse>
  void GetNamedList(const YAML::Node& map, const char* key, Parse parse, const char* expected,
                    std::vector<T>* out) const {
    const YAML::Node n = map[key];
    if (!n) return;
    if (!n.IsSequence()) Fail(n, std::string(key) + ": a list of " + expected + " expected");
    out->clear();
    for (const auto& e : n) {
      T value;
      const std::string name = e.as<std::string>();
      if (!parse(name, &value))
        Fail(e, std::string(key) + ": " + expected + " expected, not '" + name + "'");
      out->push_back(value);
    }
  }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// [x, y, z] in flow style.
inline void EmitVector(YAML::Emitter& e, const Eigen::Vector3d& v) {
  e << YAML::Flow << std::vector<double>{v.x(), v.y(), v.z()};
}

// {translation: [x, y, z], rotation_xyzw: [x, y, z, w]}, what Reader::ReadPose reads.
inline void EmitPose(YAML::Emitter& e, const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "translation" << YAML::Value;
  EmitVector(e, T.translation());
  e << YAML::Key << "rotation_xyzw" << YAML::Value << YAML::Flow
    << std::vector<double>{q.x(), q.y(), q.z(), q.w()} << YAML::EndMap;
}

// Writes an emitted document to path; throws std::invalid_argument naming the file when writing
// fails (nothing is lost silently).
inline void WriteYamlFile(const std::string& path, const YAML::Emitter& e) {
  std::ofstream f(path);
  f << e.c_str() << "\n";
  MOCOMP_THROW_UNLESS(f.good(), path << ": writing failed");
}

// Runs f(), the reading of a YAML document named `name`: an exception of yaml-cpp's for a node of
// the wrong kind (a scalar where a map is expected, a key that is not text) becomes
// std::invalid_argument "NAME:LINE: problem", as every other problem of the file is.
template <class F>
auto WithYamlErrors(const std::string& name, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    std::string where = name;
    if (e.mark.line >= 0) where += ":" + std::to_string(e.mark.line + 1);
    throw std::invalid_argument(where + ": " + e.msg);
  }
}

// Throws std::invalid_argument "NAME:LINE: key 'k' is given twice (first on line L)" for a map
// that has a key twice: yaml-cpp keeps both and a lookup finds the first, so the second setting
// would be ignored without a word.
inline void CheckNoRepeatedKeys(const YAML::Node& node, const std::string& name) {
  if (node.IsSequence()) {
    for (const YAML::Node& child : node) CheckNoRepeatedKeys(child, name);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    if (kv.first.IsScalar()) {
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), line);
      MOCOMP_THROW_UNLESS(fresh, name << ":" << line << ": key '" << kv.first.Scalar()
                                      << "' is given twice (first on line " << it->second << ")");
    }
    CheckNoRepeatedKeys(kv.second, name);
  }
}

// Parses a YAML document named `name`; a syntax error or a repeated key names it and the line.
inline YAML::Node ParseYaml(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  CheckNoRepeatedKeys(root, name);
  return root;
}

// Loads a YAML file; a missing file, a syntax error or a repeated key names the file (and line).
inline YAML::Node LoadFile(const std::string& path) {
  MOCOMP_THROW_UNLESS(IsFile(path), path << ": no such file");
  return ParseYaml(ReadWholeFile(path), path);
}

}  // namespace mocomp::io

#endif  // MOCOMP_IO_YAML_READER_H_
