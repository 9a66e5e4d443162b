#include "mocomp/core/pose_trajectory.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

Pose Waypoint(double z_m, double yaw_rad) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0.0, 0.0, z_m);
  T.linear() = ExpSo3(Eigen::Vector3d(0.0, 0.0, yaw_rad));
  return T;
}

TEST(PoseTrajectory, MovesAlongTheGeodesicBetweenWaypointsAndHoldsOutside) {
  const PoseTrajectory tr({1.0, 3.0}, {Waypoint(0.15, 0.0), Waypoint(0.05, 0.4)});
  EXPECT_TRUE(tr.At(0.0).isApprox(Waypoint(0.15, 0.0)));
  EXPECT_TRUE(tr.At(5.0).isApprox(Waypoint(0.05, 0.4)));
  // Halfway: half the relative twist.
  const Pose mid = tr.At(2.0);
  const Vector6d xi = LogSe3(Inverse(Waypoint(0.15, 0.0)) * Waypoint(0.05, 0.4));
  EXPECT_NEAR((LogSe3(Inverse(Waypoint(0.15, 0.0)) * mid) - 0.5 * xi).norm(), 0.0, 1e-12);
  EXPECT_NEAR(LogSo3(mid.linear()).z(), 0.2, 1e-12);
  // Continuous at a waypoint.
  EXPECT_LT(Distance(tr.At(3.0 - 1e-9), tr.At(3.0 + 1e-9)).translation_m, 1e-9);
}

TEST(PoseTrajectory, ConstantTrajectoryAndNanTime) {
  const PoseTrajectory tr(Waypoint(0.15, 0.1));
  EXPECT_TRUE(tr.At(-3.0).isApprox(Waypoint(0.15, 0.1)));
  EXPECT_TRUE(tr.At(std::numeric_limits<double>::quiet_NaN()).isApprox(Waypoint(0.15, 0.1)));
}

TEST(PoseTrajectory, RejectsUnorderedTimesAndNonRigidPoses) {
  EXPECT_THROW(PoseTrajectory({1.0, 1.0}, {Waypoint(0.1, 0), Waypoint(0.2, 0)}),
               std::invalid_argument);
  EXPECT_THROW(PoseTrajectory({1.0}, {}), std::invalid_argument);
  Pose scaled = Waypoint(0.1, 0.0);
  scaled.linear() *= 2.0;
  EXPECT_THROW(PoseTrajectory({0.0}, {scaled}), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
