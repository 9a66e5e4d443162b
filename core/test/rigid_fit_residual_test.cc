// The rigid fit's residual across and along the line of sight (RigidFitResidual), which the
// EKF's covariance matching uses to learn the markers' noise apart from the motion's.

#include "mocomp/core/rigid_fit_residual.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

MarkerBody Body() {
  return {{{0.0, 0.0, 0.0}, {0.08, 0.0, 0.01}, {0.0, 0.06, -0.01}, {0.05, 0.05, 0.02}}};
}

// The body 1.5 m in front of two cameras, turned a little; markers drawn from noise's covariance
// scaled by `scale` (or exact with rng null).
std::vector<MarkerObservation> Seen(const MarkerNoiseModel& noise, std::mt19937_64* rng,
                                    double scale = 1.0) {
  const Pose W_T_B = MakePose({0.05, -0.1, 1.5}, {0.2, -0.3, 0.1});
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<MarkerObservation> seen;
  const MarkerBody body = Body();
  for (int i = 0; i < static_cast<int>(body.markers.size()); ++i) {
    MarkerObservation o;
    o.marker = i;
    o.W_p = W_T_B * body.markers[i];
    if (rng) {
      const Eigen::LLT<Eigen::Matrix3d> llt(scale * noise.Covariance(o.W_p));
      o.W_p += llt.matrixL() * Eigen::Vector3d(n(*rng), n(*rng), n(*rng));
    }
    seen.push_back(o);
  }
  return seen;
}

TEST(RigidFitResidual, ItsPartsAcrossAndAlongHaveTheirExpectationsWhenTheNoiseIsRight) {
  const MarkerNoiseModel noise(1e-4, 3e-4, {{-0.25, 0, 0}, {0.25, 0, 0}});
  std::mt19937_64 rng(4);
  double lateral = 0.0, along = 0.0;
  MarkerFitResidual r;
  const int frames = 4000;
  for (int k = 0; k < frames; ++k) {
    const auto seen = Seen(noise, &rng);
    r = RigidFitResidual(Body(), seen.data(), 4, 0.0, noise, 1.0, 1.0);
    lateral += r.chi2_lateral / r.dof_lateral;
    along += r.chi2_along / r.dof_along;
  }
  // The dof the fit leaves: 3 n - 6 in all, each part within its rank (n along, 2 n across).
  EXPECT_NEAR(r.dof_lateral + r.dof_along, 6.0, 1e-9);
  EXPECT_GT(r.dof_along, 0.0);
  EXPECT_LT(r.dof_along, 4.0);
  EXPECT_GT(r.dof_lateral, 0.0);
  EXPECT_LT(r.dof_lateral, 8.0);
  // Means of chi2 / dof over 4000 frames: 1 to within 4 sigmas (sqrt(2 / (dof frames))).
  EXPECT_NEAR(lateral / frames, 1.0, 4.0 * std::sqrt(2.0 / (r.dof_lateral * frames)));
  EXPECT_NEAR(along / frames, 1.0, 4.0 * std::sqrt(2.0 / (r.dof_along * frames)));
}

TEST(RigidFitResidual, ScalesWithTheNoiseAndIsZeroForExactMarkers) {
  const MarkerNoiseModel noise(1e-4, 3e-4, {{-0.25, 0, 0}, {0.25, 0, 0}});
  std::mt19937_64 rng(5);
  double lateral = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const auto seen = Seen(noise, &rng, 4.0);
    // Under factors that match the noise the ratio is 1; under the configured noise 4.
    lateral += RigidFitResidual(Body(), seen.data(), 4, 0.0, noise, 4.0, 4.0).chi2_lateral /
               RigidFitResidual(Body(), seen.data(), 4, 0.0, noise, 1.0, 1.0).chi2_lateral;
  }
  EXPECT_NEAR(lateral / 1000, 0.25, 1e-9);
  const auto exact = Seen(noise, nullptr);
  const MarkerFitResidual r = RigidFitResidual(Body(), exact.data(), 4, 0.0, noise, 1.0, 1.0);
  EXPECT_LT(r.chi2_lateral + r.chi2_along, 1e-12);
}

TEST(RigidFitResidual, WithoutCamerasBothPartsAreTheWholeAndTooFewMarkersGiveNone) {
  const MarkerNoiseModel noise(1e-4, 3e-4, {});
  std::mt19937_64 rng(6);
  const auto seen = Seen(noise, &rng);
  const MarkerFitResidual r = RigidFitResidual(Body(), seen.data(), 4, 0.0, noise, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(r.dof_lateral, 6.0);
  EXPECT_DOUBLE_EQ(r.dof_along, 6.0);
  EXPECT_DOUBLE_EQ(r.chi2_lateral, r.chi2_along);
  EXPECT_GT(r.chi2_lateral, 0.0);
  EXPECT_EQ(RigidFitResidual(Body(), seen.data(), 2, 0.0, noise, 1.0, 1.0).dof_lateral, 0.0);
}

}  // namespace
}  // namespace mocomp
