#ifndef MOCOMP_SIM_MOTION_COMPENSATION_EXPERIMENT_H_
#define MOCOMP_SIM_MOTION_COMPENSATION_EXPERIMENT_H_

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mocomp/core/motion_compensation.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/pose_trajectory.h"
#include "mocomp/core/task_space_controller.h"
#include "mocomp/sim/compensation_link.h"
#include "mocomp/sim/sensor_faults.h"
#include "mocomp/sim/task_space_experiment.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::sim {

// Paper V.B: the robot holds a virtual tool O_T_M_des on a freely moving target. The robot side
// is the task-space experiment's (true arm with kinematic errors, observer), the target side the
// tracking experiment's (IMU, stereo OTS with occlusions, EKF). One OTS sees both: the target's
// frames come at robot.ots's rate and latency and use its quality threshold (the stream of
// target.ots is not read).
struct MotionCompensationScenario {
  std::string description = "hand-held platform, paper V.B";
  TaskSpaceScenario robot = TaskSpaceScenario::Default();
  TrackingScenario target = TrackingScenario::Default();
  // The virtual tool: the robot's marker body 0.15 m from the target along the target's z, or
  // a trajectory of it (times in motion time, s after settle_s).
  PoseTrajectory O_T_M_des = PoseTrajectory(Pose(Eigen::Translation3d(0.0, 0.0, 0.15)));
  double settle_s = 3.0;     // target at rest: the EKF starts, the observer converges
  double ramp_in_s = 1.0;    // then its motion fades in
  double duration_s = 30.0;  // of motion, after settle_s
  // Test cases: a total blackout of the target's markers, an outlier jump of all target
  // markers, both in motion time (s after settle_s).
  double blackout_start_s = -1.0, blackout_duration_s = 0.0;
  double jump_start_s = -1.0, jump_duration_s = 0.0;
  Eigen::Vector3d jump_m = Eigen::Vector3d(0.02, 0.0, 0.0);
  // Faults of the target's sensors between the simulator and the EKF (sensor_faults.h).
  std::vector<SensorFault> faults;
  uint64_t seed = 1;

  // The default of `mocomp simulate`: a hand-held platform moved by 50-150 mm and +-15 deg
  // for 30 s, partial occlusions down to a single marker, no total blackout.
  static MotionCompensationScenario Default();
  bool IsValid(std::string* why) const;
  // target with this scenario's seed and robot.ots's rate and latency; the run places it where
  // the resting robot's virtual tool points and shifts its times by settle_s.
  TrackingScenario Target() const;
};

struct MotionCompensationOptions {
  MotionCompensationScenario scenario = MotionCompensationScenario::Default();
  TaskSpaceControllerOptions controller;
  MotionCompensatorOptions compensator;
  double log_rate_hz = 200.0;
  // One command per IMU sample instead of one per robot cycle: the compensator steps when a
  // sample arrives (core's ImuRateCompensator), and the robot continues the last two commands
  // between samples (ExtrapolateCommand). The rate of the live service, `mocomp serve
  // --compensate`; the in-process twin of `mocomp simulate --live`. Needs a constant O_T_M_des.
  bool command_per_imu_sample = false;
  // Called once per simulated second with the simulation time (long runs: bench/soak.cc).
  std::function<void(double t_s)> each_second;

  bool IsValid(std::string* why) const;
};

struct MotionCompensationSample {
  double t_s = 0.0;
  Eigen::Vector3d W_p_motion = Eigen::Vector3d::Zero();  // target displacement from its start
  Eigen::Vector3d W_r_motion = Eigen::Vector3d::Zero();  // and rotation (rotation vector)
  Eigen::Vector3d W_e_p = Eigen::Vector3d::Zero();  // tool error: tool's target minus true target
  Eigen::Vector3d W_e_r = Eigen::Vector3d::Zero();
  Vector6d B_xi_Bk = Vector6d::Zero();  // the observer's correction
  bool holding = false;
};

struct ErrorSummary {
  double rms = 0.0, max = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rms", &rms);
    a->Visit("max", &max);
  }
};

struct MotionCompensationSummary {
  // The virtual tool's error against the true target, from the start of the motion.
  ErrorSummary tool_error_mm, tool_error_deg;
  // The same against the target as the OTS measures it (the paper's figure), at OTS frames
  // with 3+ markers.
  ErrorSummary ots_error_mm, ots_error_deg;
  // Where the tool error comes from, over the same samples: the EKF's estimate against the
  // true target at the estimate's time, and the target that the compensator's command implies
  // (the commanded marker pose through the desired relative pose) against the true target: the
  // tool adds the arm's and the observer's share to the command's.
  ErrorSummary estimate_error_mm, command_error_mm;
  double motion_range_mm = 0.0;  // largest extent of the target's motion along any axis
  double motion_range_deg = 0.0;
  int64_t holds = 0;         // times the supervisor started to hold
  double hold_time_s = 0.0;  // time it held (or never started to follow), from the start
  // With faults: from the first fault's start until the EKF's counters or the supervisor
  // showed it (SensorFaultInjector::DetectionSignal); NaN when nothing did (absorbed).
  double fault_detected_after_s = std::nan("");
  // The EKF's covariance was symmetric and positive definite at every check (once a second).
  bool covariance_ok = true;
  std::vector<std::string> hold_reasons;    // each change of the reason, in order
  std::vector<double> hold_reason_times_s;  // when each came (motion time)
  double max_command_speed_mps = 0.0;
  double max_command_accel_mps2 = 0.0;
  double max_joint_speed_radps = 0.0;  // of the joint command (the IK's output)
  bool stable = true;
  double final_error_mm = 0.0;  // tool error in the last 0.5 s (max)

  // The keys of summary.json's per-mode figures and of the Python dict.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("tool_error_mm", &tool_error_mm);
    a->Visit("tool_error_deg", &tool_error_deg);
    a->Visit("ots_error_mm", &ots_error_mm);
    a->Visit("ots_error_deg", &ots_error_deg);
    a->Visit("estimate_error_mm", &estimate_error_mm);
    a->Visit("command_error_mm", &command_error_mm);
    a->Visit("motion_range_mm", &motion_range_mm);
    a->Visit("motion_range_deg", &motion_range_deg);
    a->Visit("max_command_speed_mps", &max_command_speed_mps);
    a->Visit("max_command_accel_mps2", &max_command_accel_mps2);
    a->Visit("max_joint_speed_radps", &max_joint_speed_radps);
    a->Visit("holds", &holds);
    a->Visit("hold_time_s", &hold_time_s);
    a->Visit("hold_reasons", &hold_reasons);
    a->Visit("hold_reason_times_s", &hold_reason_times_s);
    a->Visit("fault_detected_after_s", &fault_detected_after_s);
    a->Visit("covariance_ok", &covariance_ok);
    a->Visit("final_error_mm", &final_error_mm);
    a->Visit("stable", &stable);
  }
};

struct MotionCompensationRun {
  MotionCompensationSummary summary;
  std::vector<MotionCompensationSample> samples;
};

// One run in the given mode; deterministic for the scenario's seed (both modes see the same
// target motion and the same sensor noise). Throws std::invalid_argument for invalid options.
MotionCompensationRun RunMotionCompensation(const MotionCompensationOptions& options,
                                            CompensationMode mode);

// A run with one command per IMU sample whose target side is `link` (the EKF and the compensator
// there, e.g. a `mocomp serve --compensate` set up with LiveCompensationSetupFor); null runs
// them per robot cycle in this process. Holds and hold reasons come from the link's replies.
MotionCompensationRun RunMotionCompensation(const MotionCompensationOptions& options,
                                            CompensationMode mode, CompensationLink* link);

// What the target side of a command-per-IMU-sample run needs to give the in-process run's
// figures: the target's filter, the compensator (workspace centred on the robot's start) and the
// desired relative pose. Throws std::invalid_argument for invalid options or a varying O_T_M_des.
struct LiveCompensationSetup {
  OtsImuEkfOptions filter;
  MotionCompensatorOptions compensator;
  Pose O_T_M_des = Pose::Identity();
};
LiveCompensationSetup LiveCompensationSetupFor(const MotionCompensationOptions& options,
                                               CompensationMode mode);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_MOTION_COMPENSATION_EXPERIMENT_H_
