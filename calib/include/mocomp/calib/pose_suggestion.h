#ifndef MOCOMP_CALIB_POSE_SUGGESTION_H_
#define MOCOMP_CALIB_POSE_SUGGESTION_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mocomp/core/calibration_sample.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp::calib {

// Which pose to take next in a robot-world/hand-eye calibration: D-optimal experiment design.
//
// The registration's 12 tangent parameters x = [rot W_T_B, p W_T_B, rot H_T_M, p H_T_M] have,
// to first order, the covariance (sum_i J_i^T J_i)^-1, with J_i the whitened Jacobian of sample
// i's marker residuals (Ceres's, of MarkerResidual, at the current solution). A new sample at
// configuration q adds J(q)^T J(q), which needs no measurement: its markers are predicted. The
// D-optimal choice maximises log det of the information, i.e. shrinks the volume of the
// uncertainty ellipsoid most; taken greedily, one configuration after another, each with the
// information of those before it.
struct PoseSuggestionOptions {
  int count = 5;  // how many configurations to suggest
  // The tracker is assumed to see every marker of the body at a candidate (its field of view and
  // occlusions are not modelled): pass candidates it can see.

  bool IsValid(std::string* why) const;
};

struct PoseSuggestion {
  int candidate = -1;  // index into the candidates
  JointVector q;
  // 0.5 log det(I_after / I_before): the entropy the sample removes (nats); ln 2 halves the
  // volume of the uncertainty ellipsoid.
  double information_gain_nats = 0.0;
  // The expected 1-sigma after this suggestion and those before it, [x, y, z (m); rotation
  // about x, y, z (rad, of the frame itself)] as in RobotWorldHandEyeSummary.
  Vector6d sigma_W_T_B = Vector6d::Zero();
  Vector6d sigma_H_T_M = Vector6d::Zero();
};

struct PoseSuggestionSummary {
  // 1-sigma from the session's samples alone, from the same first-order information (infinite
  // along directions they do not determine).
  Vector6d sigma_W_T_B = Vector6d::Zero();
  Vector6d sigma_H_T_M = Vector6d::Zero();
  std::vector<PoseSuggestion> suggestions;  // in the order to take them
};

// Ranks `candidates` (joint vectors of the session's chain) for the registration W_T_B, H_T_M
// fitted to `session` (e.g. SolveRobotWorldHandEye's), in the session's marker noise: scale
// noise_lateral_m and noise_along_m by the fit's noise_scale first for sigmas in the data's. Throws
// std::invalid_argument for invalid options, no candidates or a candidate of the wrong size or with
// non-finite joints.
PoseSuggestionSummary SuggestPoses(const CalibrationSession& session, const Pose& W_T_B,
                                   const Pose& H_T_M, const std::vector<JointVector>& candidates,
                                   const PoseSuggestionOptions& options = {});

// `count` configurations drawn uniformly inside [q_lo, q_hi] clipped to the chain's joint limits
// (seeded), keeping those whose hand origin lies in `Bk_box` when one is given (at most 100 count
// draws are tried, so fewer come back when the box is hard to reach).
std::vector<JointVector> SampleCandidateConfigurations(const std::vector<DhJoint>& chain,
                                                       const JointVector& q_lo,
                                                       const JointVector& q_hi, int count,
                                                       uint64_t seed,
                                                       const Eigen::AlignedBox3d* Bk_box = nullptr);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_POSE_SUGGESTION_H_
