#ifndef MOCOMP_SIM_TASK_SPACE_EXPERIMENT_H_
#define MOCOMP_SIM_TASK_SPACE_EXPERIMENT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/task_space_controller.h"
#include "mocomp/sim/joint_controller.h"
#include "mocomp/sim/kinematic_errors.h"
#include "mocomp/sim/ots_model.h"

namespace mocomp::sim {

// The physical setup of the paper's task-space experiment (V.A): a flexible-joint arm seen by
// an OTS, with a true arm that differs from the nominal model the controller knows.
struct TaskSpaceScenario {
  ArmModel nominal_arm = ArmModel::MiroLike();
  KinematicErrorOptions errors;
  bool perfect_model = false;  // true arm = nominal, registration exact
  // Controller tuning (JointControllerGains::Tuned) of the robot's own joint controller.
  double joint_bandwidth_hz = 8.0;
  double joint_damping_ratio = 0.9;
  double joint_torque_gain = 1.0;
  double joint_integral_hz = 0.5;
  double torque_sensor_noise_nm = 0.02;  // 1 sigma per sample
  OtsOptions ots;
  MarkerBody robot_markers;       // geometry of body M, in M
  Pose W_T_B = Pose::Identity();  // true registration of the base in W
  Pose H_T_M = Pose::Identity();  // true pose of the marker body on the hand
  JointVector q_start;            // link side (rad)
  double robot_rate_hz = 3000.0;
  int physics_substeps = 2;

  // The default: the MIRO-like arm in the middle of its workspace, its base 1.6 m in front of
  // the OTS and rotated by 17 deg about z (paper, footnote 2), four markers on the hand.
  static TaskSpaceScenario Default();
  bool IsValid(std::string* why) const;
};

struct TaskSpaceExperimentOptions {
  TaskSpaceScenario scenario = TaskSpaceScenario::Default();
  TaskSpaceControllerOptions controller;
  // The commanded move: distance_m along W_direction, trapezoidal speed profile.
  double distance_m = 0.100;
  Eigen::Vector3d W_direction = Eigen::Vector3d::UnitY();
  double slow_speed_mps = 0.01;
  double fast_speed_mps = 0.1;
  double accel_mps2 = 1.0;
  double settle_before_s = 2.0;  // at rest before the move: the observer converges
  double hold_after_s = 3.0;     // at rest after the move
  double steady_window_s = 1.0;  // the steady error is the mean error over the last window
  double settle_threshold_m = 1e-4;
  // OTS frames captured in [dropout_start_s, dropout_start_s + dropout_duration_s) are lost.
  double dropout_start_s = -1.0;
  double dropout_duration_s = 0.0;
  double log_rate_hz = 300.0;
  uint64_t seed = 1;

  bool IsValid(std::string* why) const;
};

// One logged instant of a run. Errors are true minus desired, in W.
struct TaskSpaceSample {
  double t_s = 0.0;
  Eigen::Vector3d W_p_des = Eigen::Vector3d::Zero();   // desired marker position (m)
  Eigen::Vector3d W_p_true = Eigen::Vector3d::Zero();  // true marker position (m)
  Eigen::Vector3d W_e_p = Eigen::Vector3d::Zero();     // position error (m)
  Eigen::Vector3d W_e_r = Eigen::Vector3d::Zero();     // orientation error, rotation vector (rad)
  Vector6d B_xi_Bk = Vector6d::Zero();  // Log of the correction in use [translation m; rot rad]
  bool observer_holding = false;
};

struct TaskSpaceRunSummary {
  double speed_mps = 0.0;
  bool observer = false;
  double motion_start_s = 0.0;
  double motion_end_s = 0.0;
  double steady_error_m = 0.0;    // mean |position error| over the steady window
  double steady_error_rad = 0.0;  // mean orientation error angle over the steady window
  double settle_time_s = 0.0;     // from motion end until |e_p| stays < threshold; NaN if never
  double max_error_m = 0.0;       // from motion start to the end
  double max_error_rad = 0.0;
  double final_correction_m = 0.0;  // |translation| of the correction at the end
  int64_t ots_frames_accepted = 0;
  int64_t ots_frames_lost = 0;  // dropped by the dropout window or too few markers
  bool stable = true;           // no NaN, error bounded (< 50 mm)

  // The keys of summary.json's runs and of Python's RunTaskSpaceMove (mm, deg, s); speed and
  // observer are the keys the runs are filed under.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("steady_error_mm", &steady_error_m, kMmPerM);
    a->Visit("steady_error_deg", &steady_error_rad, kDegPerRad);
    a->Visit("settle_time_s", &settle_time_s);
    a->Visit("max_error_mm", &max_error_m, kMmPerM);
    a->Visit("max_error_deg", &max_error_rad, kDegPerRad);
    a->Visit("final_correction_mm", &final_correction_m, kMmPerM);
    a->Visit("motion_start_s", &motion_start_s);
    a->Visit("motion_end_s", &motion_end_s);
    a->Visit("ots_frames_accepted", &ots_frames_accepted);
    a->Visit("ots_frames_lost", &ots_frames_lost);
    a->Visit("stable", &stable);
  }
};

struct TaskSpaceRun {
  TaskSpaceRunSummary summary;
  std::vector<TaskSpaceSample> samples;
};

// One move at speed_mps with or without the observer. Deterministic for options.seed.
// Throws std::invalid_argument for invalid options.
TaskSpaceRun RunTaskSpaceMove(const TaskSpaceExperimentOptions& options, double speed_mps,
                              bool use_observer);

// The four runs of Fig. 4 and 5: slow and fast, each without and with the observer.
struct TaskSpaceExperimentResult {
  TaskSpaceRun slow_no_observer, slow_observer, fast_no_observer, fast_observer;
};
TaskSpaceExperimentResult RunTaskSpaceExperiment(const TaskSpaceExperimentOptions& options);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_TASK_SPACE_EXPERIMENT_H_
