#ifndef MOCOMP_IO_COMPENSATOR_CONFIG_H_
#define MOCOMP_IO_COMPENSATOR_CONFIG_H_

#include <string>

#include <yaml-cpp/yaml.h>

#include "mocomp/core/frames.h"
#include "mocomp/core/motion_compensation.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::io {

// The motion compensator's settings in YAML, in scenario files and in a session's config.yaml:
//
//   compensator: {mode: predictive, command_cutoff_hz: 10, predictive_cutoff_hz: 4,
//                 arm_delay_s: 0, adaptive_velocity: true, adaptive_velocity_gain: 0.95,
//                 velocity_noise_mps: 0.006}
//   supervisor:  {max_time_without_frame_s: 0.25, max_sigma_p_m: 0.002, max_jump_m: 0.005,
//                 workspace_center_m: [x, y, z], workspace_half_extent_m: [x, y, z],
//                 max_speed_mps: 0.5, max_accel_mps2: 5, max_rate_radps: 2,
//                 max_angular_accel_radps2: 20, resume_after_s: 0.2}
//
// Every key is optional over *options. `mode` is read only when with_mode (a scenario's mode is
// the command line's). Unknown keys and bad values fail "FILE:LINE: problem".
void ReadCompensatorSections(const Reader& r, const YAML::Node& root, bool with_mode,
                             MotionCompensatorOptions* options);
// Writes the same two maps, every key (workspace_center_m too).
void EmitCompensatorSections(YAML::Emitter& e, const MotionCompensatorOptions& options);

// What `mocomp serve --compensate` takes from a session's config.yaml: the two maps above and the
// desired relative pose of the robot's marker body on the target, `O_T_M_des: POSE` (needed).
struct CompensatorConfig {
  MotionCompensatorOptions compensator;
  Pose O_T_M_des = Pose::Identity();
  // supervisor.workspace_center_m was given; otherwise the server centres the workspace box on
  // the robot's first reported pose.
  bool has_workspace_center = false;
};
CompensatorConfig ReadCompensatorConfig(const std::string& path);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_COMPENSATOR_CONFIG_H_
