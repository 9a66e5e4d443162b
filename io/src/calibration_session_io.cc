#include "mocomp/io/calibration_session_io.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/check.h"
#include "mocomp/io/arm_model_io.h"
#include "mocomp/io/csv_reader.h"
#include "mocomp/io/yaml_fields.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::io {

namespace {

CalibrationSession ReadCalibrationSessionFiles(const std::string& dir) {
  MOCOMP_THROW_UNLESS(IsFolder(dir), dir << ": not a calibration session folder");
  const std::string cfg_path = dir + "/config.yaml";
  const YAML::Node root = LoadFile(cfg_path);
  const Reader r(cfg_path);
  r.OnlyKeys(root, "config.yaml", {"robot", "bodies", "ots", "W_T_B", "H_T_M", "source"});
  CalibrationSession p;
  ArmModel arm = ArmModel::MiroLike();
  if (const YAML::Node robot = root["robot"]) {
    const std::string v = robot.as<std::string>();
    if (v != "default") {
      std::filesystem::path f(v);
      if (f.is_relative()) f = std::filesystem::path(dir) / f;
      arm = LoadArmModel(f.string());
    }
  }
  p.chain = arm.dh;
  const YAML::Node bodies = root["bodies"];
  if (!bodies || !bodies["robot"] || !bodies["robot"]["markers"]) {
    r.Fail(root, "bodies.robot.markers is needed: the robot body's marker geometry in M");
  }
  for (const auto& m : bodies["robot"]["markers"])
    p.robot_markers.markers.push_back(r.Vector3(m, "markers[]"));
  if (p.robot_markers.markers.size() < 3)
    r.Fail(bodies["robot"], "the robot body needs 3 or more markers");
  if (const YAML::Node ots = root["ots"]) {
    YamlFieldReader::ReadValidFields(r, ots, "ots", &p.ots);
  }
  std::map<int, int> index;  // sample id -> position
  std::vector<int> ids;
  for (const JointVector& q :
       ReadJointConfigurations(dir + "/samples.csv", static_cast<int>(p.chain.size()), &ids)) {
    index[ids[p.samples.size()]] = static_cast<int>(p.samples.size());
    p.samples.push_back({q, {}});
  }
  const std::string ots_path = dir + "/ots.csv";
  ReadCsv(ots_path, {"sample", "body", "marker", "x", "y", "z", "quality"},
          [&](const std::vector<std::string_view>& f, int line) {
            if (f[1] != "robot") return;
            const int id = ParseCsvIndex(f[0], ots_path, line, "sample");
            MOCOMP_THROW_UNLESS(index.count(id), ots_path << ":" << line << ": sample " << id
                                                          << " is not in samples.csv");
            MarkerObservation m;
            m.marker = ParseCsvIndex(f[2], ots_path, line, "marker");
            m.W_p << ParseCsvNumber(f[3], ots_path, line, "x"),
                ParseCsvNumber(f[4], ots_path, line, "y"),
                ParseCsvNumber(f[5], ots_path, line, "z");
            m.quality = ParseCsvNumber(f[6], ots_path, line, "quality");
            p.samples[index[id]].markers.push_back(m);
          });
  return p;
}

}  // namespace

std::vector<JointVector> ReadJointConfigurations(const std::string& path, int num_joints,
                                                 std::vector<int>* ids) {
  MOCOMP_THROW_UNLESS(num_joints >= 1 && num_joints <= JointVector::MaxRowsAtCompileTime,
                      path << ": " << num_joints << " joints asked for");
  std::vector<std::string> header{"sample"};
  for (int i = 1; i <= num_joints; ++i) header.push_back("q" + std::to_string(i));
  std::set<int> seen;
  std::vector<JointVector> out;
  if (ids) ids->clear();
  ReadCsv(path, header, [&](const std::vector<std::string_view>& f, int line) {
    const int id = ParseCsvIndex(f[0], path, line, "sample");
    MOCOMP_THROW_UNLESS(seen.insert(id).second,
                        path << ":" << line << ": sample ids must be distinct integers");
    JointVector q(num_joints);
    for (int i = 0; i < num_joints; ++i)
      q[i] = ParseCsvNumber(f[1 + i], path, line, header[1 + i].c_str());
    MOCOMP_THROW_UNLESS(q.allFinite(), path << ":" << line << ": joint values must be finite");
    out.push_back(q);
    if (ids) ids->push_back(id);
  });
  return out;
}

void WriteJointConfigurations(const std::string& path, const std::vector<JointVector>& q) {
  std::ofstream s(path);
  s << "sample";
  const Eigen::Index n = q.empty() ? 0 : q[0].size();
  for (Eigen::Index i = 1; i <= n; ++i) s << ",q" << i;
  s << "\n" << std::setprecision(15);
  for (size_t k = 0; k < q.size(); ++k) {
    s << k;
    for (Eigen::Index i = 0; i < q[k].size(); ++i) s << "," << q[k][i];
    s << "\n";
  }
  MOCOMP_THROW_UNLESS(s.good(), path << ": writing failed");
}

CalibrationSession ReadCalibrationSession(const std::string& dir) {
  return WithYamlErrors(dir + "/config.yaml", [&] { return ReadCalibrationSessionFiles(dir); });
}

void WriteCalibrationSession(const std::string& dir, const CalibrationSession& p) {
  std::filesystem::create_directories(dir);
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << YAML::BeginMap << YAML::Key << "robot" << YAML::Value << "default";
  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap << YAML::Key << "robot" << YAML::Value
    << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : p.robot_markers.markers) EmitVector(e, m);
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  YamlFieldWriter::WriteFields(&e, "ots", p.ots);
  e << YAML::EndMap;
  WriteYamlFile(dir + "/config.yaml", e);
  std::vector<JointVector> q;
  for (const CalibrationSample& sample : p.samples) q.push_back(sample.q);
  WriteJointConfigurations(dir + "/samples.csv", q);
  std::ofstream o(dir + "/ots.csv");
  o << "sample,body,marker,x,y,z,quality\n" << std::setprecision(12);
  for (size_t k = 0; k < p.samples.size(); ++k) {
    for (const MarkerObservation& m : p.samples[k].markers) {
      o << k << ",robot," << m.marker << "," << m.W_p.x() << "," << m.W_p.y() << "," << m.W_p.z()
        << "," << m.quality << "\n";
    }
  }
  MOCOMP_THROW_UNLESS(o.good(), dir << ": writing the calibration session failed");
}

}  // namespace mocomp::io
