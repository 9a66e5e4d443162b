#ifndef MOCOMP_SIM_CALIBRATION_EXPERIMENT_H_
#define MOCOMP_SIM_CALIBRATION_EXPERIMENT_H_

#include <cstdint>
#include <vector>

#include "mocomp/core/calibration_sample.h"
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
  uint64_t seed = 1;
};

struct CalibrationData {
  CalibrationSession session;     // nominal kinematics, markers, noise model and the samples
  Pose W_T_B = Pose::Identity();  // truth
  Pose H_T_M = Pose::Identity();
  std::vector<int> bumped;        // indices of the bumped samples
};

CalibrationData SimulateCalibration(const CalibrationScenario& scenario);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_CALIBRATION_EXPERIMENT_H_
