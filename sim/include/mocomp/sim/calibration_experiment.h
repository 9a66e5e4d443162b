#ifndef MOCOMP_SIM_CALIBRATION_EXPERIMENT_H_
#define MOCOMP_SIM_CALIBRATION_EXPERIMENT_H_

#include <cstdint>
#include <vector>

#include "mocomp/core/calibration_sample.h"
#include "mocomp/sim/kinematic_errors.h"
#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::sim {

// A simulated calibration session: the arm at random configurations around its start, the OTS
// measuring the robot's markers (anisotropic noise), some samples with a bumped marker.
struct CalibrationScenario {
  TaskSpaceScenario robot = TaskSpaceScenario::Default();
  int num_samples = 40;
  double joint_spread_rad = 0.5;   // uniform +- around q_start on every joint
  std::vector<int> moving_joints;  // empty: all; e.g. {0} for rotations about one axis only
  int bumped_samples = 2;          // one marker moved by bump_m in these (spread over the session)
  double bump_m = 2e-3;
  // The true arm differs from the nominal DH model by these errors (issue 4: 0.5 mm on a and d,
  // 0.05 deg on alpha and the joint offsets, 1 sigma) when kinematic_error is set.
  bool kinematic_error = false;
  KinematicErrorOptions kinematic_errors = CalibrationKinematicErrors();
  uint64_t seed = 1;

  static KinematicErrorOptions CalibrationKinematicErrors();
};

struct CalibrationData {
  CalibrationSession session;     // nominal kinematics, markers, noise model and the samples
  Pose W_T_B = Pose::Identity();  // truth
  Pose H_T_M = Pose::Identity();
  std::vector<int> bumped;          // indices of the bumped samples
  std::vector<DhJoint> true_chain;  // the arm that made the samples (nominal without errors)
};

CalibrationData SimulateCalibration(const CalibrationScenario& scenario);

// The corrections that turn the session's nominal chain into the true one, in the order of
// RobotWorldHandEyeSummary::dh_correction: [da (m), dalpha (rad), dd (m), dtheta (rad)] per joint.
Eigen::VectorXd TrueDhCorrections(const CalibrationData& data);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_CALIBRATION_EXPERIMENT_H_
