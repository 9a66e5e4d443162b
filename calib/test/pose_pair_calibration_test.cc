#include "mocomp/calib/pose_pair_calibration.h"

#include "mocomp/calib/cross_validation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp::calib {
namespace {

// n pairs whose residual (Z B_i)^-1 A_i X is Exp(e_i), e_i Gaussian with per-axis sigma_m and
// sigma_rad; the pairs in `outliers` get a gross error (50 mm, 20 deg) instead.
PosePairProblem NoisyPairs(const Pose& X, const Pose& Z, uint64_t seed, int n, double sigma_m,
                           double sigma_rad, const std::vector<int>& outliers = {}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  PosePairProblem p;
  for (int i = 0; i < n; ++i) {
    const Pose B = testing::RandomPose(&rng, 0.3);
    Vector6d e;
    for (int k = 0; k < 3; ++k) e[k] = sigma_m * g(rng);
    for (int k = 3; k < 6; ++k) e[k] = sigma_rad * g(rng);
    if (std::count(outliers.begin(), outliers.end(), i)) {
      e.head<3>() = Eigen::Vector3d(0.05, 0.0, 0.0);
      e.tail<3>() = Eigen::Vector3d(0.0, 0.35, 0.0);
    }
    p.A.push_back(Z * B * ExpSe3(e) * Inverse(X));
    p.B.push_back(B);
  }
  return p;
}

TEST(PosePairCalibration, TheNoiseScaleComesFromTheDataAndOnlyRealOutliersStandOut) {
  const Pose X = MakePose({0.05, 0.0, 0.1}, {0.1, 0.2, -0.3});
  const Pose Z = MakePose({0.3, 0.4, 1.2}, {1.0, -0.5, 0.2});
  // 42 pairs as from an AR tag seen by a camera on an arm (3.3 mm and 2.3 deg per axis and
  // pair, about 5.7 mm / 4 deg in norm), three of them gross outliers.
  const std::vector<int> injected = {7, 19, 33};
  PosePairProblem p = NoisyPairs(X, Z, 11, 42, 3.3e-3, 0.04, injected);
  p.sigma_m = 5e-3;  // a scale for other data: 5 mm / 0.29 deg per pair
  p.sigma_rad = 5e-3;
  const PosePairSummary s = SolveAxZb(p);
  ASSERT_TRUE(s.converged);
  EXPECT_EQ(s.outliers, injected);
  // The fitted per-axis scale is the simulated one (3.3 mm, 0.04 rad) to the sampling error of
  // 39 good pairs and the fit's own degrees of freedom.
  EXPECT_NEAR(s.sigma_m, 3.3e-3, 0.8e-3);
  EXPECT_NEAR(s.sigma_rad, 0.04, 0.01);
  for (int i : injected) EXPECT_GT(s.pair_normalised[i], 5.0);
  EXPECT_TRUE(testing::IsNearPose(s.X, X, 0.01, 0.02));
  // At a scale fixed for other data nearly every pair is an "outlier": that is what a fixed
  // scale did to such data.
  PosePairOptions fixed;
  fixed.scale_from_data = false;
  EXPECT_GT(SolveAxZb(p, fixed).outliers.size(), 30u);
}

// The sigmas of X and Z are honest: over seeded data sets the errors fall inside 1 and 2 sigma
// as often as a Gaussian's do (68.3 %, 95.4 %). Measured: 64.0 / 94.3 % here (60 seeds x 12
// correlated components, a sampling error of about 3 points), 65.8 / 94.9 % at 100 seeds;
// before the rotations' sigmas were about the frame's own axes 67.5 / 94.8 % at 300, with the
// true noise instead of the fitted scale 68.1 / 94.9 %.
// Pairs the fit has not seen are predicted worse than the fitted ones (by about
// sqrt((1 + 12/6N) / (1 - 12/6N)), 1.1 at 40 pairs), and not by much on clean data.
TEST(PosePairCalibration, HeldOutErrorIsAboveTheFitsResidualAndTheCurveEndsAtIt) {
  const Pose X = MakePose({0.05, 0.0, 0.1}, {0.1, 0.2, -0.3});
  const Pose Z = MakePose({0.3, 0.4, 1.2}, {1.0, -0.5, 0.2});
  const PosePairProblem p = NoisyPairs(X, Z, 7, 40, 1e-3, 5e-3);
  const PosePairSummary fit = SolveAxZb(p);
  const HeldOutError cv = CrossValidateAxZb(p, 5);
  EXPECT_EQ(cv.pairs, 40);
  EXPECT_GT(cv.rms_translation_m, fit.rms_translation_m);
  EXPECT_LT(cv.rms_translation_m, 1.5 * fit.rms_translation_m);
  EXPECT_GT(cv.rms_rotation_rad, fit.rms_rotation_rad);
  EXPECT_LT(cv.rms_rotation_rad, 1.5 * fit.rms_rotation_rad);
  const std::vector<LearningCurvePoint> curve = AxZbLearningCurve(p, {10, 15, 30, 40}, 5);
  ASSERT_EQ(curve.size(), 3u);  // 10 pairs are too few for 5 folds
  EXPECT_EQ(curve.front().pairs, 15);
  EXPECT_DOUBLE_EQ(curve.back().held_out.rms_translation_m, cv.rms_translation_m);
  EXPECT_THROW(CrossValidateAxZb(p, 1), std::invalid_argument);
  EXPECT_THROW(CrossValidateAxZb(p, 20), std::invalid_argument);
}

TEST(PosePairCalibration, TheSigmasOfXAndZCoverTheirErrors) {
  const Pose X = MakePose({0.05, 0.0, 0.1}, {0.1, 0.2, -0.3});
  const Pose Z = MakePose({0.3, 0.4, 1.2}, {1.0, -0.5, 0.2});
  int inside1 = 0, inside2 = 0, total = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const PosePairProblem p = NoisyPairs(X, Z, seed, 30, 2e-3, 0.02);
    const PosePairSummary s = SolveAxZb(p);
    ASSERT_TRUE(s.converged);
    for (const auto& [estimate, truth, sigma] :
         {std::tuple<Pose, Pose, Vector6d>{s.X, X, s.sigma_X}, {s.Z, Z, s.sigma_Z}}) {
      // The sigmas are of the right perturbation: R_estimate = R_true Exp(dtheta).
      const Vector6d err = testing::PoseError(estimate, truth);
      for (int k = 0; k < 6; ++k) {
        ASSERT_TRUE(std::isfinite(sigma[k]) && sigma[k] > 0.0);
        const double z = std::abs(err[k]) / sigma[k];
        inside1 += z < 1.0;
        inside2 += z < 2.0;
        ++total;
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(inside1) / total, 0.683, 0.06);
  EXPECT_NEAR(static_cast<double>(inside2) / total, 0.954, 0.04);
}

}  // namespace
}  // namespace mocomp::calib

namespace mocomp::calib {
namespace {

// Hand-eye motions that all turn about one axis of the B frame (a robot flange that only
// spins): the translation of X along that axis (R_X e_z in X's parent frame) is not determined
// by A_i X = Z B_i. The result says so, with the direction, and a varied set says nothing.
TEST(PosePairCalibration, ATranslationTheMotionsDoNotDetermineIsNamedWithItsDirection) {
  const Pose X = MakePose({0.05, 0.0, 0.1}, {0.1, 0.2, -0.3});
  const Pose Z = MakePose({0.3, 0.4, 1.2}, {1.0, -0.5, 0.2});
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  PosePairProblem p;
  for (int i = 0; i < 30; ++i) {
    // About z by up to 86 deg, about x and y by 0.3 deg: a spin with a little wobble.
    const Pose B = MakePose({0.3 * g(rng), 0.3 * g(rng), 0.3 * g(rng)},
                            {0.005 * g(rng), 0.005 * g(rng), angle(rng)});
    Vector6d e;
    for (int k = 0; k < 3; ++k) e[k] = 5e-4 * g(rng);
    for (int k = 3; k < 6; ++k) e[k] = 2e-3 * g(rng);
    p.A.push_back(Z * B * ExpSe3(e) * Inverse(X));
    p.B.push_back(B);
  }
  const PosePairSummary spin = SolveAxZb(p);
  ASSERT_TRUE(spin.converged);
  const Eigen::Vector3d axis = X.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::abs(spin.X_translation.weakest_direction.dot(axis)), 0.95);
  EXPECT_GT(spin.X_translation.weakest_sigma_m, 10.0 * spin.X_translation.across_sigma_m);
  EXPECT_GT(spin.condition_number, 100.0);
  EXPECT_TRUE(std::any_of(spin.warnings.begin(), spin.warnings.end(), [](const std::string& w) {
    return w.find("X's translation is poorly determined along") != std::string::npos;
  })) << ::testing::PrintToString(spin.warnings);

  const PosePairSummary varied = SolveAxZb(NoisyPairs(X, Z, 5, 30, 5e-4, 2e-3));
  ASSERT_TRUE(varied.converged);
  EXPECT_LT(varied.X_translation.weakest_sigma_m, 3.0 * varied.X_translation.across_sigma_m);
  EXPECT_LT(varied.condition_number, spin.condition_number / 10.0);
  for (const std::string& w : varied.warnings) {
    EXPECT_EQ(w.find("poorly determined"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace mocomp::calib
