#ifndef MOCOMP_CALIB_CROSS_VALIDATION_H_
#define MOCOMP_CALIB_CROSS_VALIDATION_H_

#include <vector>

#include "mocomp/calib/pose_pair_calibration.h"
#include "mocomp/calib/robot_world_hand_eye.h"

namespace mocomp::calib {

// k-fold cross-validation of SolveAxZb: the pairs are split into `folds` contiguous blocks, in
// their order, and each block is predicted by the X and Z fitted on the other blocks (its
// residuals Log((Z B_i)^-1 A_i X), as the fit's). Contiguous, because neighbouring pairs of a
// stream share their motion and their errors: folds that interleave them would measure the
// fit on data it has nearly seen. Throws std::invalid_argument for folds < 2 or fewer than 3
// pairs per fold.
HeldOutError CrossValidateAxZb(const PosePairProblem& problem, int folds = 5,
                               const PosePairOptions& options = {});

struct LearningCurvePoint {
  int pairs = 0;  // the size of the subset
  HeldOutError held_out;
};

// The held-out error against the number of pairs, which says whether more poses still help:
// for each size n, n pairs taken evenly along the problem's order (so that each subset spans the
// whole motion), cross-validated as above. Sizes below 3 * folds are skipped.
std::vector<LearningCurvePoint> AxZbLearningCurve(const PosePairProblem& problem,
                                                  const std::vector<int>& sizes, int folds = 5,
                                                  const PosePairOptions& options = {});

// The samples of `session` at `indices`, in that order, as a session of their own (a fold, a
// subset for a learning curve). Throws std::invalid_argument for an index past the end.
CalibrationSession SamplesAt(const CalibrationSession& session, const std::vector<int>& indices);

// The same for the marker calibration: the samples in `folds` contiguous blocks, each block's
// measured markers predicted by the W_T_B and H_T_M fitted on the others (with the kinematic
// corrections when options.estimate_kinematics). The held-out RMS includes the markers' own
// noise, as the fit's residual does: the gap between them is what the fit has learnt of its
// own samples' errors.
MarkerHeldOutError CrossValidateRobotWorldHandEye(const CalibrationSession& session, int folds = 5,
                                                  const RobotWorldHandEyeOptions& options = {});

struct MarkerLearningCurvePoint {
  int samples = 0;
  MarkerHeldOutError held_out;
};
// Held-out marker RMS against the number of samples, subsets taken evenly along the session as
// for the pose pairs. Sizes below 3 * folds are skipped.
std::vector<MarkerLearningCurvePoint> RobotWorldHandEyeLearningCurve(
    const CalibrationSession& session, const std::vector<int>& sizes, int folds = 5,
    const RobotWorldHandEyeOptions& options = {});

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_CROSS_VALIDATION_H_
