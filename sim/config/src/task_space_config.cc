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

void ReadOts(const Reader& r, const YAML::Node& n, OtsOptions* o) {
  io::YamlFieldReader::ReadFields(r, n, "ots", o);
  std::string why;
  if (!o->IsValid(&why)) r.Fail(n, "ots: " + why);
}

void ReadMarkers(const Reader& r, const YAML::Node& n, MarkerBody* body, const char* name) {
  r.OnlyKeys(n, std::string("bodies.") + name, {"markers"});
  const YAML::Node m = n["markers"];
  if (!m || !m.IsSequence() || m.size() < 3) {
    r.Fail(n, std::string("bodies.") + name + ".markers: 3 or more [x, y, z] expected");
  }
  body->markers.clear();
  for (const auto& p : m) body->markers.push_back(r.Vector3(p, "markers[]"));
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
    r.OnlyKeys(c, "controller",
               {"rate_hz", "physics_substeps", "bandwidth_hz", "damping_ratio", "torque_gain",
                "integral_hz", "torque_sensor_noise_nm"});
    r.Get(c, "rate_hz", &sc.robot_rate_hz);
    r.Get(c, "physics_substeps", &sc.physics_substeps);
    r.Get(c, "bandwidth_hz", &sc.joint_bandwidth_hz);
    r.Get(c, "damping_ratio", &sc.joint_damping_ratio);
    r.Get(c, "torque_gain", &sc.joint_torque_gain);
    r.Get(c, "integral_hz", &sc.joint_integral_hz);
    r.Get(c, "torque_sensor_noise_nm", &sc.torque_sensor_noise_nm);
  }
  if (const YAML::Node n = root["ots"]) ReadOts(r, n, &sc.ots);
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
    r.OnlyKeys(
        e, "kinematic_errors",
        {"perfect_model", "dh_length_sigma_m", "dh_angle_sigma_deg", "joint_offset_sigma_deg",
         "stiffness_rel_sigma", "registration_sigma_m", "registration_sigma_deg"});
    r.Get(e, "perfect_model", &sc.perfect_model);
    r.Get(e, "dh_length_sigma_m", &sc.errors.dh_length_sigma_m);
    r.Get(e, "dh_angle_sigma_deg", &sc.errors.dh_angle_sigma_rad, kDeg);
    r.Get(e, "joint_offset_sigma_deg", &sc.errors.joint_offset_sigma_rad, kDeg);
    r.Get(e, "stiffness_rel_sigma", &sc.errors.stiffness_rel_sigma);
    r.Get(e, "registration_sigma_m", &sc.errors.registration_sigma_m);
    r.Get(e, "registration_sigma_deg", &sc.errors.registration_sigma_rad, kDeg);
  }
  if (const YAML::Node n = root["observer"]) {
    DisplacementObserverOptions& ob = o.controller.observer;
    r.OnlyKeys(
        n, "observer",
        {"cutoff_hz", "speed_gain_hz_per_mps", "max_cutoff_hz", "lowpass_poles",
         "characteristic_length_m", "history_s", "max_jump_m", "max_jump_deg", "hold_after_s"});
    r.Get(n, "cutoff_hz", &ob.cutoff_hz);
    r.Get(n, "speed_gain_hz_per_mps", &ob.speed_gain_hz_per_mps);
    r.Get(n, "max_cutoff_hz", &ob.max_cutoff_hz);
    r.Get(n, "lowpass_poles", &ob.lowpass_poles);
    r.Get(n, "characteristic_length_m", &ob.characteristic_length_m);
    r.Get(n, "history_s", &ob.history_s);
    r.Get(n, "max_jump_m", &ob.max_jump_m);
    r.Get(n, "max_jump_deg", &ob.max_jump_rad, kDeg);
    r.Get(n, "hold_after_s", &ob.hold_after_s);
  }
  if (const YAML::Node n = root["ik"]) {
    DifferentialIkOptions& ik = o.controller.ik;
    r.OnlyKeys(n, "ik",
               {"task_gain", "damping_min", "damping_max", "singular_threshold",
                "posture_gain_per_s", "limit_margin_deg", "max_joint_speed_deg_s"});
    r.Get(n, "task_gain", &ik.task_gain);
    r.Get(n, "damping_min", &ik.damping_min);
    r.Get(n, "damping_max", &ik.damping_max);
    r.Get(n, "singular_threshold", &ik.singular_threshold);
    r.Get(n, "posture_gain_per_s", &ik.posture_gain_per_s);
    r.Get(n, "limit_margin_deg", &ik.limit_margin_rad, kDeg);
    r.Get(n, "max_joint_speed_deg_s", &ik.max_joint_speed_rad_s, kDeg);
  }
  if (const YAML::Node n = root["task_space"]) {
    r.OnlyKeys(n, "task_space",
               {"distance_m", "direction", "slow_speed_mps", "fast_speed_mps", "accel_mps2",
                "settle_before_s", "hold_after_s", "steady_window_s", "settle_threshold_m",
                "dropout_start_s", "dropout_duration_s", "log_rate_hz"});
    r.Get(n, "distance_m", &o.distance_m);
    if (n["direction"]) o.W_direction = r.Vector3(n["direction"], "direction");
    r.Get(n, "slow_speed_mps", &o.slow_speed_mps);
    r.Get(n, "fast_speed_mps", &o.fast_speed_mps);
    r.Get(n, "accel_mps2", &o.accel_mps2);
    r.Get(n, "settle_before_s", &o.settle_before_s);
    r.Get(n, "hold_after_s", &o.hold_after_s);
    r.Get(n, "steady_window_s", &o.steady_window_s);
    r.Get(n, "settle_threshold_m", &o.settle_threshold_m);
    r.Get(n, "dropout_start_s", &o.dropout_start_s);
    r.Get(n, "dropout_duration_s", &o.dropout_duration_s);
    r.Get(n, "log_rate_hz", &o.log_rate_hz);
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

std::vector<double> Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

TaskSpaceExperimentOptions ParseTaskSpaceConfig(const std::string& text, const std::string& name,
                                                const TaskSpaceExperimentOptions& defaults) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return io::WithYamlErrors(name, [&] { return Apply(Reader(name), root, defaults); });
}

TaskSpaceExperimentOptions LoadTaskSpaceConfig(const std::string& path,
                                               const TaskSpaceExperimentOptions& defaults) {
  return io::WithYamlErrors(path, [&] { return Apply(Reader(path), LoadFile(path), defaults); });
}

std::string DumpTaskSpaceConfig(const TaskSpaceExperimentOptions& o) {
  const TaskSpaceScenario& sc = o.scenario;
  const ArmModel& arm = sc.nominal_arm;
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "robot" << YAML::Value << "default";
  e << YAML::Key << "arm" << YAML::Value;
  io::EmitArmModel(&e, arm);

  e << YAML::Key << "controller" << YAML::Value << YAML::BeginMap << YAML::Key << "rate_hz"
    << YAML::Value << sc.robot_rate_hz << YAML::Key << "physics_substeps" << YAML::Value
    << sc.physics_substeps << YAML::Key << "bandwidth_hz" << YAML::Value << sc.joint_bandwidth_hz
    << YAML::Key << "damping_ratio" << YAML::Value << sc.joint_damping_ratio << YAML::Key
    << "torque_gain" << YAML::Value << sc.joint_torque_gain << YAML::Key << "integral_hz"
    << YAML::Value << sc.joint_integral_hz << YAML::Key << "torque_sensor_noise_nm" << YAML::Value
    << sc.torque_sensor_noise_nm << YAML::EndMap;

  io::YamlFieldWriter::WriteFields(&e, "ots", sc.ots);

  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap << YAML::Key << "robot" << YAML::Value
    << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : sc.robot_markers.markers) e << YAML::Flow << Vec(m);
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "W_T_B" << YAML::Value;
  EmitPose(e, sc.W_T_B);
  e << YAML::Key << "H_T_M" << YAML::Value;
  EmitPose(e, sc.H_T_M);
  std::vector<double> q_deg;
  for (int i = 0; i < sc.q_start.size(); ++i) q_deg.push_back(sc.q_start[i] / kDeg);
  e << YAML::Key << "q_start_deg" << YAML::Value << YAML::Flow << q_deg;

  const KinematicErrorOptions& ke = sc.errors;
  e << YAML::Key << "kinematic_errors" << YAML::Value << YAML::BeginMap << YAML::Key
    << "perfect_model" << YAML::Value << sc.perfect_model << YAML::Key << "dh_length_sigma_m"
    << YAML::Value << ke.dh_length_sigma_m << YAML::Key << "dh_angle_sigma_deg" << YAML::Value
    << ke.dh_angle_sigma_rad / kDeg << YAML::Key << "joint_offset_sigma_deg" << YAML::Value
    << ke.joint_offset_sigma_rad / kDeg << YAML::Key << "stiffness_rel_sigma" << YAML::Value
    << ke.stiffness_rel_sigma << YAML::Key << "registration_sigma_m" << YAML::Value
    << ke.registration_sigma_m << YAML::Key << "registration_sigma_deg" << YAML::Value
    << ke.registration_sigma_rad / kDeg << YAML::EndMap;

  const DisplacementObserverOptions& ob = o.controller.observer;
  e << YAML::Key << "observer" << YAML::Value << YAML::BeginMap << YAML::Key << "cutoff_hz"
    << YAML::Value << ob.cutoff_hz << YAML::Key << "speed_gain_hz_per_mps" << YAML::Value
    << ob.speed_gain_hz_per_mps << YAML::Key << "max_cutoff_hz" << YAML::Value << ob.max_cutoff_hz
    << YAML::Key << "lowpass_poles" << YAML::Value << ob.lowpass_poles << YAML::Key
    << "characteristic_length_m" << YAML::Value << ob.characteristic_length_m << YAML::Key
    << "history_s" << YAML::Value << ob.history_s << YAML::Key << "max_jump_m" << YAML::Value
    << ob.max_jump_m << YAML::Key << "max_jump_deg" << YAML::Value << ob.max_jump_rad / kDeg
    << YAML::Key << "hold_after_s" << YAML::Value << ob.hold_after_s << YAML::EndMap;

  const DifferentialIkOptions& ik = o.controller.ik;
  e << YAML::Key << "ik" << YAML::Value << YAML::BeginMap << YAML::Key << "task_gain" << YAML::Value
    << ik.task_gain << YAML::Key << "damping_min" << YAML::Value << ik.damping_min << YAML::Key
    << "damping_max" << YAML::Value << ik.damping_max << YAML::Key << "singular_threshold"
    << YAML::Value << ik.singular_threshold << YAML::Key << "posture_gain_per_s" << YAML::Value
    << ik.posture_gain_per_s << YAML::Key << "limit_margin_deg" << YAML::Value
    << ik.limit_margin_rad / kDeg << YAML::Key << "max_joint_speed_deg_s" << YAML::Value
    << ik.max_joint_speed_rad_s / kDeg << YAML::EndMap;

  e << YAML::Key << "task_space" << YAML::Value << YAML::BeginMap << YAML::Key << "distance_m"
    << YAML::Value << o.distance_m << YAML::Key << "direction" << YAML::Value << YAML::Flow
    << Vec(o.W_direction) << YAML::Key << "slow_speed_mps" << YAML::Value << o.slow_speed_mps
    << YAML::Key << "fast_speed_mps" << YAML::Value << o.fast_speed_mps << YAML::Key << "accel_mps2"
    << YAML::Value << o.accel_mps2 << YAML::Key << "settle_before_s" << YAML::Value
    << o.settle_before_s << YAML::Key << "hold_after_s" << YAML::Value << o.hold_after_s
    << YAML::Key << "steady_window_s" << YAML::Value << o.steady_window_s << YAML::Key
    << "settle_threshold_m" << YAML::Value << o.settle_threshold_m << YAML::Key << "dropout_start_s"
    << YAML::Value << o.dropout_start_s << YAML::Key << "dropout_duration_s" << YAML::Value
    << o.dropout_duration_s << YAML::Key << "log_rate_hz" << YAML::Value << o.log_rate_hz
    << YAML::EndMap;
  e << YAML::Key << "seed" << YAML::Value << o.seed;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace mocomp::sim
