#include "mocomp/io/compensator_config.h"

namespace mocomp::io {

void ReadCompensatorSections(const Reader& r, const YAML::Node& root, bool with_mode,
                             MotionCompensatorOptions* o) {
  if (const YAML::Node c = root["compensator"]) {
    if (with_mode) {
      r.OnlyKeys(c, "compensator",
                 {"mode", "command_cutoff_hz", "predictive_cutoff_hz", "arm_delay_s",
                  "adaptive_velocity", "adaptive_velocity_gain", "velocity_noise_mps"});
      if (const YAML::Node m = c["mode"]) {
        const std::string name = m.as<std::string>();
        if (name != "paper" && name != "predictive") {
          r.Fail(m, "mode: paper or predictive expected, not '" + name + "'");
        }
        o->mode = ParseCompensationMode(name);
      }
    } else {
      r.OnlyKeys(c, "compensator",
                 {"command_cutoff_hz", "predictive_cutoff_hz", "arm_delay_s", "adaptive_velocity",
                  "adaptive_velocity_gain", "velocity_noise_mps"});
    }
    r.Get(c, "command_cutoff_hz", &o->command_cutoff_hz);
    r.Get(c, "predictive_cutoff_hz", &o->predictive_cutoff_hz);
    r.Get(c, "arm_delay_s", &o->arm_delay_s);
    r.Get(c, "adaptive_velocity", &o->adaptive_velocity);
    r.Get(c, "adaptive_velocity_gain", &o->adaptive_velocity_gain);
    r.Get(c, "velocity_noise_mps", &o->velocity_noise_mps);
  }
  if (const YAML::Node s = root["supervisor"]) {
    SafetySupervisorOptions& so = o->supervisor;
    r.OnlyKeys(s, "supervisor",
               {"max_time_without_frame_s", "max_sigma_p_m", "max_jump_m", "workspace_center_m",
                "workspace_half_extent_m", "max_speed_mps", "max_accel_mps2", "max_rate_radps",
                "max_angular_accel_radps2", "resume_after_s"});
    r.Get(s, "max_time_without_frame_s", &so.max_time_without_frame_s);
    r.Get(s, "max_sigma_p_m", &so.max_sigma_p_m);
    r.Get(s, "max_jump_m", &so.max_jump_m);
    if (s["workspace_center_m"]) {
      so.W_workspace_center = r.Vector3(s["workspace_center_m"], "workspace_center_m");
    }
    if (s["workspace_half_extent_m"]) {
      so.workspace_half_extent_m =
          r.Vector3(s["workspace_half_extent_m"], "workspace_half_extent_m");
    }
    r.Get(s, "max_speed_mps", &so.max_speed_mps);
    r.Get(s, "max_accel_mps2", &so.max_accel_mps2);
    r.Get(s, "max_rate_radps", &so.max_rate_radps);
    r.Get(s, "max_angular_accel_radps2", &so.max_angular_accel_radps2);
    r.Get(s, "resume_after_s", &so.resume_after_s);
  }
}

void EmitCompensatorSections(YAML::Emitter& e, const MotionCompensatorOptions& o) {
  e << YAML::Key << "compensator" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mode" << YAML::Value << CompensationModeName(o.mode);
  e << YAML::Key << "command_cutoff_hz" << YAML::Value << o.command_cutoff_hz;
  e << YAML::Key << "predictive_cutoff_hz" << YAML::Value << o.predictive_cutoff_hz;
  e << YAML::Key << "arm_delay_s" << YAML::Value << o.arm_delay_s;
  e << YAML::Key << "adaptive_velocity" << YAML::Value << o.adaptive_velocity;
  e << YAML::Key << "adaptive_velocity_gain" << YAML::Value << o.adaptive_velocity_gain;
  e << YAML::Key << "velocity_noise_mps" << YAML::Value << o.velocity_noise_mps;
  e << YAML::EndMap;
  const SafetySupervisorOptions& s = o.supervisor;
  e << YAML::Key << "supervisor" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "max_time_without_frame_s" << YAML::Value << s.max_time_without_frame_s;
  e << YAML::Key << "max_sigma_p_m" << YAML::Value << s.max_sigma_p_m;
  e << YAML::Key << "max_jump_m" << YAML::Value << s.max_jump_m;
  e << YAML::Key << "workspace_center_m" << YAML::Value;
  EmitVector(e, s.W_workspace_center);
  e << YAML::Key << "workspace_half_extent_m" << YAML::Value;
  EmitVector(e, s.workspace_half_extent_m);
  e << YAML::Key << "max_speed_mps" << YAML::Value << s.max_speed_mps;
  e << YAML::Key << "max_accel_mps2" << YAML::Value << s.max_accel_mps2;
  e << YAML::Key << "max_rate_radps" << YAML::Value << s.max_rate_radps;
  e << YAML::Key << "max_angular_accel_radps2" << YAML::Value << s.max_angular_accel_radps2;
  e << YAML::Key << "resume_after_s" << YAML::Value << s.resume_after_s;
  e << YAML::EndMap;
}

namespace {

CompensatorConfig ReadCompensatorConfigYaml(const std::string& path) {
  const YAML::Node root = LoadFile(path);
  const Reader r(path);
  if (!root.IsMap()) r.Fail(root, "a map expected");
  CompensatorConfig c;
  ReadCompensatorSections(r, root, /*with_mode=*/true, &c.compensator);
  c.has_workspace_center = root["supervisor"] && root["supervisor"]["workspace_center_m"];
  const YAML::Node des = root["O_T_M_des"];
  if (!des) r.Fail(root, "O_T_M_des is needed: the robot marker body's pose on the target");
  c.O_T_M_des = r.ReadPose(des, "O_T_M_des");
  std::string why;
  if (!c.compensator.IsValid(&why)) r.Fail(root, why);
  return c;
}

}  // namespace

CompensatorConfig ReadCompensatorConfig(const std::string& path) {
  return WithYamlErrors(path, [&] { return ReadCompensatorConfigYaml(path); });
}

}  // namespace mocomp::io
