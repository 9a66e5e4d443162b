#include "mocomp/offline/occlusion_test.h"

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp {
namespace {

TEST(OcclusionTest, BridgesBlackoutsFarBetterThanHoldingTheLastPose) {
  TrackingSession s = testing::AnalyticSession(20.0);
  s.filter.acceleration_model = AccelerationModel::kStateWithSnapPrior;
  s.filter.snap_density = 70.0;  // the analytic motion's snap
  OcclusionTestOptions o;
  o.window_s = 0.5;
  const OcclusionTestScore r = ScoreByOcclusionWindows(s, TrackingMode::kTight, o);
  // One window each second from 2 s on (a replay per phase, windows 5 s apart in each): 2 to
  // 19 s of the 20 s session.
  ASSERT_EQ(r.windows.size(), 18u);
  for (size_t k = 1; k < r.windows.size(); ++k) {
    EXPECT_NEAR(r.windows[k].start_s - r.windows[k - 1].start_s, 1.0, 1e-9);
  }
  EXPECT_NEAR(r.windows[0].end_s - r.windows[0].start_s, 0.5, 1e-9);
  // Bridged on the IMU: millimetres at most, where the target moves centimetres.
  EXPECT_LT(r.rms_m, 2e-3);
  EXPECT_GT(r.hold_rms_m, 10.0 * r.rms_m);
}

TEST(OcclusionTest, ASingleMarkerKeepsTheEstimateClose) {
  const TrackingSession s = testing::AnalyticSession(20.0);
  OcclusionTestOptions o;
  o.kind = OcclusionTestOptions::Kind::kSingleMarker;
  o.window_s = 2.0;
  const OcclusionTestScore r = ScoreByOcclusionWindows(s, TrackingMode::kTight, o);
  EXPECT_GE(r.windows.size(), 2u);
  EXPECT_LT(r.rms_m, 1e-3);
  EXPECT_GT(r.hold_rms_m, 10.0 * r.rms_m);
  for (const OcclusionWindowScore& w : r.windows) EXPECT_GT(w.n, 0);
}

TEST(OcclusionTest, BadOptionsAndTooShortSessionsAreClearErrors) {
  const TrackingSession s = testing::AnalyticSession(3.0);
  OcclusionTestOptions o;
  o.window_s = 6.0;  // longer than the period
  EXPECT_NE(testing::InvalidArgumentMessage([&] {
              ScoreByOcclusionWindows(s, TrackingMode::kTight, o);
            }).find("window_s"),
            std::string::npos);
  o.window_s = 2.0;  // no window fits after the 2 s start-up
  EXPECT_NE(testing::InvalidArgumentMessage([&] {
              ScoreByOcclusionWindows(s, TrackingMode::kTight, o);
            }).find("shorter than one window"),
            std::string::npos);
}

}  // namespace
}  // namespace mocomp
