#ifndef MOCOMP_CALIB_TRACKING_CROSS_CHECK_H_
#define MOCOMP_CALIB_TRACKING_CROSS_CHECK_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mocomp/calib/windowed_smoother.h"
#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/offline/tracking_replay.h"

namespace mocomp::calib {

struct CrossCheckOptions {
  double startup_s = 2.0;  // ignored at the start (both estimators are still converging)
  // A state disagrees when its normalised squared difference (of the pose, 6 dof, or of its
  // position or orientation alone, 3 dof) exceeds the chi-square quantile at this probability
  // (shared by the three tests) ...
  double probability = 0.99;
  // ... and the session is flagged when more than this fraction of its states disagree (a
  // consistent EKF has about 1 - probability of them).
  double max_disagreeing_fraction = 0.05;
  // The session is flagged too when the EKF's gate rejects more than this fraction of its
  // markers while the smoother (which sees the whole window) rejects fewer: the EKF's model
  // does not fit markers that are fine (a consistent EKF gates about 0.1 % at its default gate).
  // A wrong marker geometry often shows here first: the EKF stays accurate by ignoring the
  // marker, until it is the only one seen.
  double max_gated_fraction = 0.01;

  bool IsValid(std::string* why) const;
};

// How the causal EKF compares with the smoother over a session. The difference is taken in the
// EKF's error coordinates of U, d = [W_p_U,ekf - W_p_U,s ; Log(W_R_U,s^T W_R_U,ekf)], at the
// smoother's state times (the EKF interpolated between its IMU-rate outputs), and normalised
// by the covariance of the difference, d^T (P_ekf - P_s)^-1 d: both estimates use the same
// data, so the smoother's error is the EKF's minus what the later data told it, and the two
// are correlated (Rauch, Tung and Striebel). The eigenvalues of P_ekf - P_s relative to P_ekf are
// clamped to [0.1, 1]; without a smoother covariance, P_ekf alone is used.
struct CrossCheckResult {
  PoseErrorStats difference;  // of the target pose W_T_O (EKF against smoother)
  double nd2_mean = 0.0;      // mean normalised squared difference, about 6 when consistent
  double nd2_position_mean = 0.0, nd2_orientation_mean = 0.0;  // each part alone, about 3
  double threshold = 0.0;                                      // the 6-dof chi-square quantile used
  double disagreeing_fraction = 0.0;
  double ekf_gated_fraction = 0.0;       // of the markers the EKF was given
  double smoother_gated_fraction = 0.0;  // of the markers the smoother was given
  bool flagged = false;
  // Per compared state: time and normalised squared difference.
  std::vector<double> t_s, nd2;
  // Time intervals (s) in which the states disagree (neighbours within 0.1 s merged).
  std::vector<std::pair<double, double>> disagreeing_intervals;
  std::string message;
};

// Throws std::invalid_argument for invalid options or when the two have no time in common.
CrossCheckResult CrossCheckEkf(const TrackingEstimate& ekf, const SmootherResult& smoother,
                               const Pose& O_T_U, const CrossCheckOptions& options = {});

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_TRACKING_CROSS_CHECK_H_
