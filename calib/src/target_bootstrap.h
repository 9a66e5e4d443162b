#ifndef MOCOMP_CALIB_TARGET_BOOTSTRAP_H_
#define MOCOMP_CALIB_TARGET_BOOTSTRAP_H_

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "target_calibration_problem.h"

namespace mocomp::calib::internal {

// The solution the replicates start from and are compared with.
struct TargetSolution {
  Params params;
  std::vector<SmoothedState> states;
  double latency_s = 0.0;
  Eigen::Matrix3d R_ref = Eigen::Matrix3d::Identity();  // O_R_U, the rotation's reference
};

// The spread of the replicates about the solution: the RMS of replicate minus solution, per
// output (O_T_U's six, then the markers in O), per W_g component and for the latency.
struct TargetSpread {
  Eigen::VectorXd sigma_outputs;
  Eigen::Vector3d sigma_W_g = Eigen::Vector3d::Constant(std::nan(""));
  double sigma_latency_s = std::nan("");
  int replicates = 0;  // those that converged
};

// A parametric bootstrap of the calibration: every IMU sample and every marker again with fresh
// noise of the session's densities (the noise the covariance assumes), solved again from the
// solution; the latency of each replicate from the vertex of its cost's parabola through the
// solution's latency and `latency_step_s` either side. Replicate b draws from the seed
// (options.bootstrap_seed, b) whatever the number of threads, so the result is reproducible.
TargetSpread BootstrapTarget(const TrackingSession& session,
                             const TargetCalibrationOptions& options,
                             const std::vector<Frame>& frames, const TargetSolution& solution,
                             double latency_step_s);

}  // namespace mocomp::calib::internal

#endif  // MOCOMP_CALIB_TARGET_BOOTSTRAP_H_
