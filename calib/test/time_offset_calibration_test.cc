#include "mocomp/calib/time_offset_calibration.h"

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp/sim/pose_streams.h"
#include "mocomp_testing.h"

namespace mocomp::calib {
namespace {

TEST(TimeOffsetCalibration, RecoversAKnownOffsetAndTheHandEyePoses) {
  const sim::PoseStreams s = sim::SimulatePoseStreams(0.037, 0.5e-3, 2e-3, 1);
  const TimeOffsetSummary r = SolveAxZbWithTimeOffset(s.A, s.B);
  const PoseDistance dX = Distance(r.calibration.X, s.X), dZ = Distance(r.calibration.Z, s.Z);
  EXPECT_LT(dX.translation_m, 1e-3);
  EXPECT_LT(dZ.translation_m, 1e-3);
  // Taken as synchronised, the 37 ms show as millimetres of misfit (measured 2.9 mm against
  // 1.1 mm, which is the streams' noise).
  EXPECT_GT(r.without_offset.rms_translation_m, 2.0 * r.calibration.rms_translation_m);
}

TEST(TimeOffsetCalibration, ReportedSigmasMatchTheSpreadOverSeeds) {
  // Seeds 1-6, 2 mrad of rotation noise: measured errors -0.01 to +0.15 ms with a reported
  // sigma of 0.08 ms. Both sigmas, the curvature's and the one over 10 time windows, must
  // describe the errors here (white noise: the pairs are independent, and both are valid).
  double sum_e2 = 0.0, sum_sigma = 0.0, sum_sigma_windows = 0.0;
  const int n = 6;
  for (uint64_t seed = 1; seed <= n; ++seed) {
    const sim::PoseStreams s = sim::SimulatePoseStreams(0.037, 0.5e-3, 2e-3, seed);
    const TimeOffsetSummary r = SolveAxZbWithTimeOffset(s.A, s.B);
    const double e = r.offset_s - 0.037;
    EXPECT_LT(std::abs(e), 4.0 * r.sigma_offset_s) << "seed " << seed;
    ASSERT_EQ(r.window_offsets_s.size(), 10u);
    sum_e2 += e * e;
    sum_sigma += r.sigma_offset_s;
    sum_sigma_windows += r.sigma_offset_windows_s;
  }
  // sqrt(chi^2_6 / 6) lies in 0.35-1.57 with 95 % probability.
  const double ratio = std::sqrt(sum_e2 / n) / (sum_sigma / n);
  EXPECT_GT(ratio, 0.3);
  EXPECT_LT(ratio, 2.0);
  const double ratio_windows = std::sqrt(sum_e2 / n) / (sum_sigma_windows / n);
  EXPECT_GT(ratio_windows, 0.3);
  EXPECT_LT(ratio_windows, 2.0);
}

// The block bootstrap's mechanics (its statistics cost a refinement per replicate, measured in
// docs/calibration.md): the replicates, each an offset near the full data's, and their spread.
TEST(TimeOffsetCalibration, TheBlockBootstrapGivesItsReplicatesAndTheirSpread) {
  const sim::PoseStreams s = sim::SimulatePoseStreams(0.037, 0.5e-3, 2e-3, 1);
  TimeOffsetOptions o;
  o.bootstrap_replicates = 3;
  const TimeOffsetSummary r = SolveAxZbWithTimeOffset(s.A, s.B, o);
  ASSERT_EQ(r.bootstrap_offsets_s.size(), 3u);
  for (double x : r.bootstrap_offsets_s)
    EXPECT_NEAR(x, r.offset_s, 10.0 * r.sigma_offset_windows_s);
  EXPECT_GT(r.sigma_offset_bootstrap_s, 0.0);
  EXPECT_LT(r.sigma_offset_bootstrap_s, 10.0 * r.sigma_offset_windows_s);
  o.windows = 1;
  EXPECT_THROW(SolveAxZbWithTimeOffset(s.A, s.B, o), std::invalid_argument);
}

TEST(TimeOffsetCalibration, BadStreamsAreAClearError) {
  sim::PoseStreams s = sim::SimulatePoseStreams(0.0, 0.0, 0.0, 2);
  std::vector<StampedPose> few(s.B.begin(), s.B.begin() + 5);
  EXPECT_THROW(SolveAxZbWithTimeOffset(s.A, few), std::invalid_argument);
  std::vector<StampedPose> unordered = s.B;
  std::swap(unordered[10], unordered[11]);
  const std::string e =
      testing::InvalidArgumentMessage([&] { SolveAxZbWithTimeOffset(s.A, unordered); });
  EXPECT_NE(e.find("does not increase"), std::string::npos) << e;
  std::vector<StampedPose> later = s.B;
  for (auto& b : later) b.t_s += 100.0;
  EXPECT_THROW(SolveAxZbWithTimeOffset(s.A, later), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp::calib
