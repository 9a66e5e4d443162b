#include "mocomp/offline/tracking_evaluation.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

// A target at rest 2 m in front of two cameras, seen with 4 markers at 60 Hz for 4 s, and an
// estimate that is off by a fixed vector.
struct RestingTarget {
  TrackingSession session;
  TrackingEstimate estimate;

  explicit RestingTarget(const Eigen::Vector3d& W_error_m) {
    const Pose W_T_O = MakePose({0.1, 0.0, 2.0}, {0.0, 0.0, 0.0});
    session.filter.target.markers = {{0.05, 0, 0}, {0, 0.05, 0}, {0, 0, 0.05}, {-0.05, 0, 0}};
    session.filter.ots.W_cameras = {{-0.7, 0.0, 0.0}, {0.7, 0.0, 0.0}};
    for (int k = 0; k <= 240; ++k) {
      OtsFrame f;
      f.t_rx_s = k / 60.0;
      for (int j = 0; j < 4; ++j) {
        f.Add({j, W_T_O * session.filter.target.markers[j], 1.0});
      }
      session.ots.push_back(f);
      session.truth_W_T_O.push_back({k / 60.0, W_T_O});
    }
    Pose off = W_T_O;
    off.translation() += W_error_m;
    for (int k = 0; k < 2000; ++k) {
      estimate.t_s.push_back(k * 0.002);
      estimate.W_T_O.push_back(off);
    }
  }
};

TEST(TrackingEvaluation, SplitsThePositionErrorAlongAndAcrossTheLineOfSight) {
  const Eigen::Vector3d W_los = Eigen::Vector3d(0.1, 0.0, 2.0).normalized();
  const Eigen::Vector3d W_across = Eigen::Vector3d::UnitY();
  const RestingTarget r(1e-3 * W_los + 0.5e-3 * W_across);
  const PoseErrorStats s = EvaluateTracking(r.session, r.estimate).three_plus;
  ASSERT_GT(s.n, 900);
  EXPECT_NEAR(s.rms_m, std::hypot(1e-3, 0.5e-3), 1e-12);
  EXPECT_NEAR(s.rms_along_m, 1e-3, 1e-12);
  // Across: the RMS per axis of the two axes normal to the line of sight.
  EXPECT_NEAR(s.rms_across_m, 0.5e-3 / std::sqrt(2.0), 1e-12);
}

TEST(TrackingEvaluation, HasNoLineOfSightSplitWithoutCameraCentres) {
  RestingTarget r(Eigen::Vector3d(1e-3, 0.0, 0.0));
  r.session.filter.ots.W_cameras.clear();
  const PoseErrorStats s = EvaluateTracking(r.session, r.estimate).outside_blackout;
  EXPECT_NEAR(s.rms_m, 1e-3, 1e-12);
  EXPECT_TRUE(std::isnan(s.rms_along_m));
  EXPECT_TRUE(std::isnan(s.rms_across_m));
}

TEST(TrackingEvaluation, DoesNotScoreAcrossAGapInTheTruth) {
  RestingTarget r(Eigen::Vector3d(1e-3, 0.0, 0.0));
  const int all = EvaluateTracking(r.session, r.estimate).outside_blackout.n;
  // The reference lost the target for 0.5 s (2.5-3.0 s): those 250 IMU-rate samples go unscored.
  auto& truth = r.session.truth_W_T_O;
  truth.erase(std::remove_if(truth.begin(), truth.end(),
                             [](const StampedPose& p) { return p.t_s > 2.5 && p.t_s < 3.0; }),
              truth.end());
  const PoseErrorStats s = EvaluateTracking(r.session, r.estimate).outside_blackout;
  EXPECT_NEAR(s.n, all - 250, 2);
  EXPECT_NEAR(s.rms_m, 1e-3, 1e-12);
}

}  // namespace
}  // namespace mocomp
