#include "mocomp/sim/config/task_space_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "mocomp/core/check.h"
#include "mocomp/io/arm_model_io.h"
#include "mocomp/io/yaml_fields.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::sim {
namespace {

using io::EmitPose;
using io::LoadFile;
using io::Reader;

constexpr double kDeg = M_PI / 180.0;

void ReadMarkers(const Reader& r, const YAML::Node& n, MarkerBody* body, const char* name) {
  r.OnlyKeys(n, std::string("bodies.") + name, {"markers"});
  const YAML::Node m = n["markers"];
  if (!m || !m.IsSequence() || m.size() < 3) {
    r.Fail(n, std::string("bodies.") + name + ".markers: 3 or more [x, y, z] expected");
  }
  body->markers.clear();
  for (const auto& p : m) body->markers.push_back(r.Vector3(p, "markers[]"));
}

// The sections whose fields are not one struct's: each key is spelled once, here, for the reader
// and the writer.
template <class Archive>
void ControllerFields(TaskSpaceScenario* sc, Archive* a) {
  a->Visit("rate_hz", &sc->robot_rate_hz);
  a->Visit("physics_substeps", &sc->physics_substeps);
  a->Visit("bandwidth_hz", &sc->joint_bandwidth_hz);
  a->Visit("damping_ratio", &sc->joint_damping_ratio);
  a->Visit("torque_gain", &sc->joint_torque_gain);
  a->Visit("integral_hz", &sc->joint_integral_hz);
  a->Visit("torque_sensor_noise_nm", &sc->torque_sensor_noise_nm);
}

template <class Archive>
void KinematicErrorFields(TaskSpaceScenario* sc, Archive* a) {
  a->Visit("perfect_model", &sc->perfect_model);
  sc->errors.Serialize(a);
}

template <class Archive>
void MoveFields(TaskSpaceExperimentOptions* o, Archive* a) {
  a->Visit("distance_m", &o->distance_m);
  a->Visit("direction", &o->W_direction);
  a->Visit("slow_speed_mps", &o->slow_speed_mps);
  a->Visit("fast_speed_mps", &o->fast_speed_mps);
  a->Visit("accel_mps2", &o->accel_mps2);
  a->Visit("settle_before_s", &o->settle_before_s);
  a->Visit("hold_after_s", &o->hold_after_s);
  a->Visit("steady_window_s", &o->steady_window_s);
  a->Visit("settle_threshold_m", &o->settle_threshold_m);
  a->Visit("dropout_start_s", &o->dropout_start_s);
  a->Visit("dropout_duration_s", &o->dropout_duration_s);
  a->Visit("log_rate_hz", &o->log_rate_hz);
}

TaskSpaceExperimentOptions Apply(const Reader& r, const YAML::Node& root,
                                 const TaskSpaceExperimentOptions& defaults) {
  TaskSpaceExperimentOptions o = defaults;
  if (root.IsNull()) return o;
  r.OnlyKeys(root, "the configuration",
             {"robot", "arm", "controller", "ots", "bodies", "W_T_B", "H_T_M", "q_start_deg",
              "kinematic_errors", "observer", "ik", "task_space", "seed"});
  TaskSpaceScenario& sc = o.scenario;
  if (const YAML::Node robot = root["robot"]) {
    const std::string v = robot.as<std::string>();
    if (v != "default") {
      std::filesystem::path p(v);
      if (p.is_relative()) p = std::filesystem::path(r.name()).parent_path() / p;
      sc.nominal_arm = io::LoadArmModel(p.string());
    }
  }
  if (const YAML::Node arm = root["arm"]) io::ReadArmModel(r, arm, &sc.nominal_arm);
  if (const YAML::Node c = root["controller"]) {
    io::YamlFieldReader::Read(r, c, "controller", [&sc](auto* a) { ControllerFields(&sc, a); });
  }
  if (const YAML::Node n = root["ots"]) io::YamlFieldReader::ReadValidFields(r, n, "ots", &sc.ots);
  if (const YAML::Node b = root["bodies"]) {
    r.OnlyKeys(b, "bodies", {"robot", "target"});
    if (b["robot"]) ReadMarkers(r, b["robot"], &sc.robot_markers, "robot");
    // A session's config.yaml has the target too; here it would be silently unused.
    if (b["target"]) {
      r.Fail(b["target"],
             "bodies.target is not read from this file: it configures the robot side; the "
             "simulated target is the experiment's, a recorded one is in its session's "
             "config.yaml");
    }
  }
  if (root["W_T_B"]) sc.W_T_B = r.ReadPose(root["W_T_B"], "W_T_B");
  if (root["H_T_M"]) sc.H_T_M = r.ReadPose(root["H_T_M"], "H_T_M");
  if (const YAML::Node q = root["q_start_deg"]) {
    const auto v = r.Numbers(q, "q_start_deg", static_cast<size_t>(sc.nominal_arm.num_joints()));
    sc.q_start.resize(static_cast<int>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) sc.q_start[static_cast<int>(i)] = v[i] * kDeg;
  }
  if (const YAML::Node e = root["kinematic_errors"]) {
    io::YamlFieldReader::Read(r, e, "kinematic_errors",
                              [&sc](auto* a) { KinematicErrorFields(&sc, a); });
  }
  if (const YAML::Node n = root["observer"]) {
    io::YamlFieldReader::ReadFields(r, n, "observer", &o.controller.observer);
  }
  if (const YAML::Node n = root["ik"])
    io::YamlFieldReader::ReadFields(r, n, "ik", &o.controller.ik);
  if (const YAML::Node n = root["task_space"]) {
    io::YamlFieldReader::Read(r, n, "task_space", [&o](auto* a) { MoveFields(&o, a); });
  }
  if (const YAML::Node s = root["seed"]) {
    const double v = r.Number(s, "seed");
    if (v < 0 || v != std::floor(v)) r.Fail(s, "seed: a non-negative integer expected");
    o.seed = static_cast<uint64_t>(v);
  }
  std::string why;
  if (!o.IsValid(&why)) r.Fail(root, why);
  return o;
}

}  // namespace

TaskSpaceExperimentOptions ParseTaskSpaceConfig(const std::string& text, const std::string& name,
                                                const TaskSpaceExperimentOptions& defaults) {
  const YAML::Node root = io::ParseYaml(text, name);
  return io::WithYamlErrors(name, [&] { return Apply(Reader(name), root, defaults); });
}

TaskSpaceExperimentOptions LoadTaskSpaceConfig(const std::string& path,
                                               const TaskSpaceExperimentOptions& defaults) {
  return io::WithYamlErrors(path, [&] { return Apply(Reader(path), LoadFile(path), defaults); });
}

std::string DumpTaskSpaceConfig(const TaskSpaceExperimentOptions& options) {
  TaskSpaceExperimentOptions o = options;  // the field lists take non-const pointers
  TaskSpaceScenario& sc = o.scenario;
  const ArmModel& arm = sc.nominal_arm;
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "robot" << YAML::Value << "default";
  e << YAML::Key << "arm" << YAML::Value;
  io::EmitArmModel(&e, arm);

  io::YamlFieldWriter::Write(&e, "controller", [&sc](auto* a) { ControllerFields(&sc, a); });
  io::YamlFieldWriter::WriteFields(&e, "ots", sc.ots);

  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap << YAML::Key << "robot" << YAML::Value
    << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : sc.robot_markers.markers) io::EmitVector(e, m);
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "W_T_B" << YAML::Value;
  EmitPose(e, sc.W_T_B);
  e << YAML::Key << "H_T_M" << YAML::Value;
  EmitPose(e, sc.H_T_M);
  std::vector<double> q_deg;
  for (int i = 0; i < sc.q_start.size(); ++i) q_deg.push_back(sc.q_start[i] / kDeg);
  e << YAML::Key << "q_start_deg" << YAML::Value << YAML::Flow << q_deg;

  io::YamlFieldWriter::Write(&e, "kinematic_errors",
                             [&sc](auto* a) { KinematicErrorFields(&sc, a); });
  io::YamlFieldWriter::WriteFields(&e, "observer", o.controller.observer);
  io::YamlFieldWriter::WriteFields(&e, "ik", o.controller.ik);
  io::YamlFieldWriter::Write(&e, "task_space", [&o](auto* a) { MoveFields(&o, a); });
  e << YAML::Key << "seed" << YAML::Value << o.seed;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace mocomp::sim
