#include "mocomp/calib/cross_validation.h"

#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp::calib {
namespace {

// The pairs of p at `indices`, with p's noise scale.
PosePairProblem PairsAt(const PosePairProblem& p, const std::vector<int>& indices) {
  PosePairProblem out;
  out.sigma_m = p.sigma_m;
  out.sigma_rad = p.sigma_rad;
  for (int i : indices) {
    out.A.push_back(p.A[static_cast<size_t>(i)]);
    out.B.push_back(p.B[static_cast<size_t>(i)]);
  }
  return out;
}

// Fold f of `folds` contiguous blocks of n: the indices outside it (*fit) and inside (*test).
void FoldIndices(size_t n, int folds, int f, std::vector<int>* fit, std::vector<int>* test) {
  const size_t a = f * n / folds, b = (f + 1) * n / folds;
  fit->clear();
  test->clear();
  for (size_t i = 0; i < n; ++i) (i >= a && i < b ? test : fit)->push_back(static_cast<int>(i));
}

// `size` indices of n taken evenly along them, so that a subset spans the whole motion.
std::vector<int> EvenIndices(size_t n, int size) {
  std::vector<int> even;
  for (int k = 0; k < size; ++k)
    even.push_back(static_cast<int>(static_cast<size_t>(k) * n / size));
  return even;
}

}  // namespace

CalibrationSession SamplesAt(const CalibrationSession& session, const std::vector<int>& indices) {
  CalibrationSession out = session;
  out.samples.clear();
  for (int i : indices) {
    MOCOMP_THROW_UNLESS(i >= 0 && static_cast<size_t>(i) < session.samples.size(),
                        "sample " << i << " of a session of " << session.samples.size());
    out.samples.push_back(session.samples[static_cast<size_t>(i)]);
  }
  return out;
}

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
  std::vector<int> in_fit, in_test;
  for (int f = 0; f < folds; ++f) {
    FoldIndices(n, folds, f, &in_fit, &in_test);
    const PosePairSummary s = SolveAxZb(PairsAt(p, in_fit), fit);
    const PosePairProblem held = PairsAt(p, in_test);
    const auto [rms_t, rms_r] = AxZbResidualRms(held, s.X, s.Z);
    const double m = static_cast<double>(held.A.size());
    st += rms_t * rms_t * m;
    sr += rms_r * rms_r * m;
    e.pairs += static_cast<int>(held.A.size());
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
    curve.push_back({size, CrossValidateAxZb(PairsAt(p, EvenIndices(n, size)), folds, o)});
  }
  return curve;
}

MarkerHeldOutError CrossValidateRobotWorldHandEye(const CalibrationSession& session, int folds,
                                                  const RobotWorldHandEyeOptions& o) {
  MOCOMP_THROW_UNLESS(folds >= 2, "cross-validation: 2 or more folds are needed, not " << folds);
  const size_t n = session.samples.size();
  MOCOMP_THROW_UNLESS(
      n >= 3 * static_cast<size_t>(folds),
      "cross-validation: " << n << " samples for " << folds << " folds (3 per fold are needed)");
  MarkerHeldOutError e;
  e.folds = folds;
  double sum = 0.0;
  std::vector<int> fit, test;
  for (int f = 0; f < folds; ++f) {
    FoldIndices(n, folds, f, &fit, &test);
    const RobotWorldHandEyeSummary s = SolveRobotWorldHandEye(SamplesAt(session, fit), o);
    const CalibrationSession held = SamplesAt(session, test);
    int m = 0;
    const double rms = MarkerPredictionRms(held, s.W_T_B, s.H_T_M, &s.chain, &m);
    if (m > 0) sum += rms * rms * m;
    e.markers += m;
    e.samples += static_cast<int>(held.samples.size());
  }
  if (e.markers > 0) e.rms_m = std::sqrt(sum / e.markers);
  return e;
}

std::vector<MarkerLearningCurvePoint> RobotWorldHandEyeLearningCurve(
    const CalibrationSession& session, const std::vector<int>& sizes, int folds,
    const RobotWorldHandEyeOptions& o) {
  std::vector<MarkerLearningCurvePoint> curve;
  const size_t n = session.samples.size();
  for (int size : sizes) {
    if (size < 3 * folds || static_cast<size_t>(size) > n) continue;
    curve.push_back(
        {size, CrossValidateRobotWorldHandEye(SamplesAt(session, EvenIndices(n, size)), folds, o)});
  }
  return curve;
}

}  // namespace mocomp::calib
