#include "mocomp/core/point_set_fit.h"

#include <random>

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp {
namespace {

MarkerBody FourMarkers() {
  return MarkerBody{{{0, 0, 0}, {0.06, 0, 0}, {0, 0.08, 0}, {-0.05, -0.04, 0.02}}};
}

std::vector<MarkerObservation> See(const MarkerBody& body, const Pose& W_T_body) {
  std::vector<MarkerObservation> obs;
  for (size_t j = 0; j < body.markers.size(); ++j) {
    obs.push_back({static_cast<int>(j), W_T_body * body.markers[j], 1.0});
  }
  return obs;
}

TEST(FitPointSet, RecoversThePoseExactlyWithoutNoise) {
  std::mt19937_64 rng(11);
  const MarkerBody body = FourMarkers();
  for (int k = 0; k < 20; ++k) {
    const Pose T = testing::RandomPose(&rng, 2.0);
    const auto obs = See(body, T);
    const PointSetFitResult r = FitPointSet(body, obs.data(), static_cast<int>(obs.size()));
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.num_used, 4);
    EXPECT_TRUE(testing::IsNearPose(r.W_T_body, T, 1e-12, 1e-12));
    EXPECT_LT(r.rms_residual_m, 1e-12);
  }
}

TEST(FitPointSet, SkipsLowQualityNaNAndUnknownMarkers) {
  std::mt19937_64 rng(12);
  const MarkerBody body = FourMarkers();
  const Pose T = testing::RandomPose(&rng);
  auto obs = See(body, T);
  obs[0].W_p.x() = std::nan("");
  obs.push_back({7, Eigen::Vector3d::Zero(), 1.0});
  PointSetFitResult r = FitPointSet(body, obs.data(), static_cast<int>(obs.size()));
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.num_used, 3);
  EXPECT_TRUE(testing::IsNearPose(r.W_T_body, T, 1e-12, 1e-12));
  obs[1].quality = 0.2;
  r = FitPointSet(body, obs.data(), static_cast<int>(obs.size()), 0.5);
  EXPECT_FALSE(r.ok) << "two usable markers cannot give a pose";
}

TEST(FitPointSet, RefusesCollinearMarkers) {
  const MarkerBody line{{{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}}};
  const auto obs = See(line, Pose::Identity());
  EXPECT_FALSE(FitPointSet(line, obs.data(), 3).ok);
}

}  // namespace
}  // namespace mocomp
