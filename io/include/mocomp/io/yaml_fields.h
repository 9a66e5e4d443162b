#ifndef MOCOMP_IO_YAML_FIELDS_H_
#define MOCOMP_IO_YAML_FIELDS_H_

// The YAML archives of the structs that describe their fields (mocomp/core/fields.h): a reader
// that checks for unknown keys and names FILE:LINE of every problem, and a writer of the same
// keys, so that what is written reads back.

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::io {

template <class T, class = void>
struct HasIsValid : std::false_type {};
template <class T>
struct HasIsValid<T, std::void_t<decltype(std::declval<const T&>().IsValid(nullptr))>>
    : std::true_type {};

// Reads the fields of one map; keys that are absent keep their values.
class YamlFieldReader {
 public:
  YamlFieldReader(const Reader& r, const YAML::Node& map) : r_(r), map_(map) {}

  void Visit(const char* name, double* v, double factor = 1.0) const {
    r_.Get(map_, name, v, 1.0 / factor);
  }
  void Visit(const char* name, int* v) const { r_.Get(map_, name, v); }
  void Visit(const char* name, bool* v) const { r_.Get(map_, name, v); }
  void Visit(const char* name, Eigen::Vector3d* v, double factor = 1.0) const {
    if (const YAML::Node n = map_[name]) *v = r_.Vector3(n, name) / factor;
  }
  void Visit(const char* name, std::vector<Eigen::Vector3d>* v) const {
    const YAML::Node n = map_[name];
    if (!n) return;
    if (!n.IsSequence()) r_.Fail(n, std::string(name) + ": a list of [x, y, z] expected");
    v->clear();
    for (const YAML::Node& p : n) v->push_back(r_.Vector3(p, std::string(name) + "[]"));
  }
  void Visit(const char* name, std::string* v) const {
    const YAML::Node n = map_[name];
    if (!n) return;
    if (!n.IsScalar()) r_.Fail(n, std::string(name) + ": a text expected");
    *v = n.Scalar();
  }
  void Visit(const char* name, std::vector<int>* v) const {
    const YAML::Node n = map_[name];
    if (!n) return;
    if (!n.IsSequence()) r_.Fail(n, std::string(name) + ": a list of integers expected");
    v->clear();
    for (const YAML::Node& i : n) v->push_back(r_.Integer(i, name));
  }
  template <class T>
  void Visit(const char* name, T* v) const {
    if constexpr (HasFieldNames<T>::value) {
      r_.GetNamed(map_, name, FieldNames<T>::Parse, FieldNames<T>::Expected(), v);
    } else {
      static_assert(HasSerialize<T>::value, "a field of a type no archive knows");
      if (const YAML::Node n = map_[name]) ReadFields(r_, n, name, v);
    }
  }
  // A list of names, or of maps (a struct with Serialize, checked by its IsValid if it has one).
  template <class T>
  void Visit(const char* name, std::vector<T>* v) const {
    if constexpr (HasFieldNames<T>::value) {
      r_.GetNamedList(map_, name, FieldNames<T>::Parse, FieldNames<T>::Expected(), v);
    } else {
      static_assert(HasSerialize<T>::value, "a list of a type no archive knows");
      const YAML::Node n = map_[name];
      if (!n) return;
      if (!n.IsSequence()) r_.Fail(n, std::string(name) + ": a list expected");
      v->clear();
      const std::string item = std::string(name) + "[]";
      for (const YAML::Node& m : n) {
        T x;
        if constexpr (HasIsValid<T>::value) {
          ReadValidFields(r_, m, item, &x);
        } else {
          ReadFields(r_, m, item, &x);
        }
        v->push_back(std::move(x));
      }
    }
  }

  // Reads what describe(archive) visits from `map`, the section `section`: a key that is neither
  // a field nor in other_keys (which the caller reads itself) fails with the known keys listed.
  template <class Describe>
  static void Read(const Reader& r, const YAML::Node& map, const std::string& section,
                   Describe describe, const std::vector<std::string>& other_keys = {}) {
    FieldKeyList list;
    describe(&list);
    list.keys.insert(list.keys.end(), other_keys.begin(), other_keys.end());
    r.OnlyKeys(map, section, list.keys);
    YamlFieldReader reader(r, map);
    describe(&reader);
  }

  // The same for a struct with Serialize.
  template <class T>
  static void ReadFields(const Reader& r, const YAML::Node& map, const std::string& section,
                         T* object) {
    Read(r, map, section, [object](auto* a) { object->Serialize(a); });
  }

  // The same, then the struct's IsValid: an invalid section fails at its line with
  // "section: why", not later at the file's.
  template <class T>
  static void ReadValidFields(const Reader& r, const YAML::Node& map, const std::string& section,
                              T* object) {
    ReadFields(r, map, section, object);
    std::string why;
    if (!object->IsValid(&why)) r.Fail(map, section + ": " + why);
  }

 private:
  const Reader& r_;
  YAML::Node map_;
};

// Writes the fields as keys of the map the emitter is in.
class YamlFieldWriter {
 public:
  explicit YamlFieldWriter(YAML::Emitter* e) : e_(*e) {}

  void Visit(const char* name, double* v, double factor = 1.0) {
    e_ << YAML::Key << name << YAML::Value << factor * *v;
  }
  void Visit(const char* name, int* v) { e_ << YAML::Key << name << YAML::Value << *v; }
  void Visit(const char* name, bool* v) { e_ << YAML::Key << name << YAML::Value << *v; }
  void Visit(const char* name, Eigen::Vector3d* v, double factor = 1.0) {
    e_ << YAML::Key << name << YAML::Value;
    EmitVector(e_, factor * *v);
  }
  void Visit(const char* name, std::vector<Eigen::Vector3d>* v, double factor = 1.0) {
    e_ << YAML::Key << name << YAML::Value << YAML::BeginSeq;
    for (const Eigen::Vector3d& p : *v) EmitVector(e_, factor * p);
    e_ << YAML::EndSeq;
  }
  void Visit(const char* name, std::vector<double>* v, double factor = 1.0) {
    e_ << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double x : *v) e_ << factor * x;
    e_ << YAML::EndSeq;
  }
  void Visit(const char* name, std::string* v) { e_ << YAML::Key << name << YAML::Value << *v; }
  void Visit(const char* name, Pose* v) {
    e_ << YAML::Key << name << YAML::Value;
    EmitPose(e_, *v);
  }
  template <class T>
  void Visit(const char* name, T* v) {
    e_ << YAML::Key << name << YAML::Value;
    if constexpr (HasFieldNames<T>::value) {
      e_ << FieldNames<T>::Name(*v);
    } else if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
      // A matrix (a correlation) as its rows, to 4 significant digits: for the eye.
      e_ << YAML::BeginSeq;
      for (Eigen::Index i = 0; i < v->rows(); ++i) {
        e_ << YAML::Flow << YAML::BeginSeq;
        for (Eigen::Index j = 0; j < v->cols(); ++j) e_ << YAML::DoublePrecision(4) << (*v)(i, j);
        e_ << YAML::EndSeq;
      }
      e_ << YAML::EndSeq;
    } else {
      e_ << YAML::BeginMap;
      v->Serialize(this);
      e_ << YAML::EndMap;
    }
  }
  // Names and numbers in a flow list, texts one per line, structs as a list of flow maps.
  template <class T>
  void Visit(const char* name, std::vector<T>* v) {
    e_ << YAML::Key << name << YAML::Value;
    if constexpr (HasFieldNames<T>::value) {
      e_ << YAML::Flow << YAML::BeginSeq;
      for (const T& x : *v) e_ << FieldNames<T>::Name(x);
    } else if constexpr (std::is_arithmetic_v<T>) {
      e_ << YAML::Flow << YAML::BeginSeq;
      for (const T& x : *v) e_ << x;
    } else if constexpr (std::is_same_v<T, std::string>) {
      e_ << YAML::BeginSeq;
      for (const T& x : *v) e_ << x;
    } else {
      e_ << YAML::BeginSeq;
      for (T x : *v) {
        e_ << YAML::Flow << YAML::BeginMap;
        x.Serialize(this);
        e_ << YAML::EndMap;
      }
    }
    e_ << YAML::EndSeq;
  }

  // Writes `section: {fields of describe}`; the describers take a copy, as Serialize is not const.
  template <class Describe>
  static void Write(YAML::Emitter* e, const char* section, Describe describe) {
    *e << YAML::Key << section << YAML::Value << YAML::BeginMap;
    YamlFieldWriter w(e);
    describe(&w);
    *e << YAML::EndMap;
  }
  template <class T>
  static void WriteFields(YAML::Emitter* e, const char* section, T object) {
    Write(e, section, [&object](auto* a) { object.Serialize(a); });
  }

 private:
  YAML::Emitter& e_;
};

}  // namespace mocomp::io

#endif  // MOCOMP_IO_YAML_FIELDS_H_
