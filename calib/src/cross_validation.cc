#include "mocomp/calib/cross_validation.h"

#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {

HeldOutError CrossValidateAxZb(const PosePairProblem& p, int folds, const PosePairOptions& o) {
  MOCOMP_THROW_UNLESS(folds >= 2, "cross-validation: 2 or more folds are needed, not " << folds);
  const size_t n = p.A.size();
  MOCOMP_THROW_UNLESS(
      p.B.size() == n && n >= 3 * static_cast<size_t>(folds),
      "cross-validation: " << n << " pairs for " << folds << " folds (3 per fold are needed)");
  PosePairOptions fit = o;
  fit.covariance = false;  // only X and Z are used
  HeldOutError e;
  e.folds = folds;
  double st = 0.0, sr = 0.0;
  for (int f = 0; f < folds; ++f) {
    const size_t a = f * n / folds, b = (f + 1) * n / folds;
    PosePairProblem train;
    train.sigma_m = p.sigma_m;
    train.sigma_rad = p.sigma_rad;
    for (size_t i = 0; i < n; ++i) {
      if (i >= a && i < b) continue;
      train.A.push_back(p.A[i]);
      train.B.push_back(p.B[i]);
    }
    const PosePairSummary s = SolveAxZb(train, fit);
    for (size_t i = a; i < b; ++i) {
      const PoseDistance d = Distance(s.Z * p.B[i], p.A[i] * s.X);
      st += d.translation_m * d.translation_m;
      sr += d.rotation_rad * d.rotation_rad;
      ++e.pairs;
    }
  }
  e.rms_translation_m = std::sqrt(st / e.pairs);
  e.rms_rotation_rad = std::sqrt(sr / e.pairs);
  return e;
}

std::vector<LearningCurvePoint> AxZbLearningCurve(const PosePairProblem& p,
                                                  const std::vector<int>& sizes, int folds,
                                                  const PosePairOptions& o) {
  std::vector<LearningCurvePoint> curve;
  const size_t n = p.A.size();
  for (int size : sizes) {
    if (size < 3 * folds || static_cast<size_t>(size) > n) continue;
    PosePairProblem sub;
    sub.sigma_m = p.sigma_m;
    sub.sigma_rad = p.sigma_rad;
    for (int k = 0; k < size; ++k) {
      const size_t i = static_cast<size_t>(k) * n / static_cast<size_t>(size);
      sub.A.push_back(p.A[i]);
      sub.B.push_back(p.B[i]);
    }
    curve.push_back({size, CrossValidateAxZb(sub, folds, o)});
  }
  return curve;
}

}  // namespace mocomp::calib
