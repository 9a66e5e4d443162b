#include "mocomp/sim/config/scenario_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mocomp/core/check.h"
#include "mocomp/io/compensator_config.h"
#include "mocomp/io/respiratory_trace.h"
#include "mocomp/io/yaml_fields.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::sim {
namespace {

using io::LoadFile;
using io::Reader;

// O_T_M_des: a pose, or waypoints [{t_s: T, pose: POSE}, ...] in motion time.
PoseTrajectory ReadDesiredRelativePose(const Reader& r, const YAML::Node& n) {
  if (!n.IsSequence()) return PoseTrajectory(r.ReadPose(n, "O_T_M_des"));
  std::vector<double> t;
  std::vector<Pose> poses;
  for (const YAML::Node& w : n) {
    r.OnlyKeys(w, "O_T_M_des waypoint", {"t_s", "pose"});
    if (!w["t_s"] || !w["pose"]) r.Fail(w, "O_T_M_des: a waypoint is {t_s: T, pose: POSE}");
    t.push_back(r.Number(w["t_s"], "t_s"));
    if (t.size() > 1 && !(t.back() > t[t.size() - 2])) {
      r.Fail(w["t_s"], "O_T_M_des: the waypoint times must increase");
    }
    poses.push_back(r.ReadPose(w["pose"], "O_T_M_des.pose"));
  }
  if (t.empty()) r.Fail(n, "O_T_M_des: at least one waypoint expected");
  return PoseTrajectory(std::move(t), std::move(poses));
}

}  // namespace

namespace {

MotionCompensationOptions LoadScenarioYaml(const std::string& path,
                                           const MotionCompensationOptions& defaults) {
  const YAML::Node root = LoadFile(path);
  const Reader r(path);
  MotionCompensationOptions o = defaults;
  if (root.IsNull()) return o;
  r.OnlyKeys(root, "the scenario",
             {"description", "scenario", "filter", "compensator", "supervisor"});
  MotionCompensationScenario& sc = o.scenario;
  if (const YAML::Node d = root["description"]) sc.description = d.as<std::string>();
  if (const YAML::Node n = root["scenario"]) {
    std::string motion = "hand-held", trace_file;
    double trace_from_s = 0.0, trace_scale = 1.0;
    io::YamlFieldReader::Read(r, n, "scenario",
                              [&](auto* a) {
                                a->Visit("duration_s", &sc.duration_s);
                                a->Visit("settle_s", &sc.settle_s);
                                a->Visit("ramp_in_s", &sc.ramp_in_s);
                                a->Visit("motion", &motion);
                                a->Visit("hand_held", &sc.target.hand_held);
                                auto trace = FieldGroup{[&](auto* t) {
                                  t->Visit("file", &trace_file);
                                  t->Visit("start_s", &trace_from_s);
                                  t->Visit("scale", &trace_scale);
                                }};
                                a->Visit("trace", &trace);
                                a->Visit("occlusions", &sc.target.phases);
                                auto blackout = FieldGroup{[&](auto* b) {
                                  b->Visit("start_s", &sc.blackout_start_s);
                                  b->Visit("duration_s", &sc.blackout_duration_s);
                                }};
                                a->Visit("blackout", &blackout);
                                auto jump = FieldGroup{[&](auto* j) {
                                  j->Visit("start_s", &sc.jump_start_s);
                                  j->Visit("duration_s", &sc.jump_duration_s);
                                  j->Visit("offset_m", &sc.jump_m);
                                }};
                                a->Visit("jump", &jump);
                              },
                              {"seed", "faults", "O_T_M_des"});
    if (const YAML::Node s = n["seed"]) sc.seed = static_cast<uint64_t>(r.Number(s, "seed"));
    if (motion != "hand-held" && motion != "breathing-trace") {
      r.Fail(n["motion"], "motion: hand-held or breathing-trace expected, not '" + motion + "'");
    }
    if (motion == "breathing-trace") {
      const YAML::Node t = n["trace"];
      if (!t) r.Fail(n, "motion: breathing-trace needs trace: {file: ...}");
      if (trace_file.empty()) r.Fail(t, "trace.file is needed");
      std::filesystem::path file(trace_file);
      if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
      const io::Trace trace = io::ReadRespiratoryTrace(file.lexically_normal().string());
      sc.target.trace_t_s.clear();
      sc.target.trace_W_displacement_m.clear();
      for (size_t i = 0; i < trace.t_s.size(); ++i) {
        if (trace.t_s[i] < trace.t_s.front() + trace_from_s) continue;
        sc.target.trace_t_s.push_back(trace.t_s[i]);
        sc.target.trace_W_displacement_m.push_back(trace_scale * trace.p_m[i]);
      }
      if (sc.target.trace_t_s.size() < 4) r.Fail(t, "trace.start_s leaves fewer than 4 samples");
    }
    if (const YAML::Node faults = n["faults"]) {
      if (!faults.IsSequence()) r.Fail(faults, "faults: a list expected");
      for (const YAML::Node& f : faults) {
        SensorFault fault;
        if (f.IsMap() && !f["kind"]) r.Fail(f, "faults[]: a kind is needed");
        io::YamlFieldReader::ReadValidFields(r, f, "faults[]", &fault);
        sc.faults.push_back(fault);
      }
    }
    if (const YAML::Node d = n["O_T_M_des"]) sc.O_T_M_des = ReadDesiredRelativePose(r, d);
  }
  if (const YAML::Node f = root["filter"]) {
    io::YamlFieldReader::ReadFields(r, f, "filter", &sc.target.filter_motion);
  }
  if (const YAML::Node s = root["supervisor"]; s && s.IsMap() && s["workspace_center_m"]) {
    r.Fail(s["workspace_center_m"], "workspace_center_m: the run centres it on the robot's start");
  }
  io::ReadCompensatorSections(r, root, /*with_mode=*/false, &o.compensator);
  std::string why;
  if (!o.IsValid(&why)) r.Fail(root, why);
  return o;
}

}  // namespace

MotionCompensationOptions LoadMotionCompensationScenario(
    const std::string& path, const MotionCompensationOptions& defaults) {
  return io::WithYamlErrors(path, [&] { return LoadScenarioYaml(path, defaults); });
}

}  // namespace mocomp::sim
