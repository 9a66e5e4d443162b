#include "mocomp/core/imu_rate_compensator.h"

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

TEST(ExtrapolateCommand, ContinuesAConstantTwistExactly) {
  Vector6d xi;
  xi << 0.1, -0.05, 0.02, 0.3, -0.2, 0.1;  // per second
  const Pose W_T_0 = MakePose(Eigen::Vector3d(0.4, 0.1, 1.2), Eigen::Vector3d(0.1, 0.2, -0.3));
  const auto at = [&](double t) { return W_T_0 * ExpSe3(xi * t); };
  for (double t : {0.0021, 0.0033, 0.0039}) {
    const PoseDistance d = Distance(ExtrapolateCommand(at(0.0), 0.0, at(0.002), 0.002, t), at(t));
    EXPECT_LT(d.translation_m, 1e-12);
    EXPECT_LT(d.rotation_rad, 1e-12);
  }
}

TEST(ExtrapolateCommand, HoldsTheLastCommandWithoutTwoDistinctTimes) {
  const Pose A = MakePose(Eigen::Vector3d(0.1, 0.0, 0.0));
  const Pose B = MakePose(Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_TRUE(ExtrapolateCommand(A, 1.0, B, 1.0, 1.5).isApprox(B));  // same time
  EXPECT_TRUE(ExtrapolateCommand(A, 0.0, B, 1.0, 0.5).isApprox(B));  // not ahead of the last
}

// The live loop is the compensator of the main job stepped at the IMU's times: fed the same EKF
// it gives the same commands as MotionCompensator stepped by hand, and a repeated time stamp
// does not step (no dt of 0 reaches the low-pass and the supervisor).
TEST(ImuRateCompensator, StepsTheCompensatorOncePerNewSample) {
  const TrackingSession s = testing::AnalyticSession(1.5);
  MotionCompensatorOptions o;
  const Pose W_T_M0 = MakePose(Eigen::Vector3d(0.0, 0.0, 0.15));
  o.supervisor.W_workspace_center = W_T_M0.translation();
  const Pose O_T_M_des = MakePose(Eigen::Vector3d(0.0, 0.0, 0.15));
  ImuRateCompensator live(o);
  EXPECT_FALSE(live.started());
  MotionCompensator by_hand(o);
  OtsImuEkf ekf(s.filter);
  live.Reset(s.imu[0].t_s, W_T_M0);
  by_hand.Reset(W_T_M0);
  EXPECT_TRUE(live.started());
  size_t j = 0;
  double last_t = s.imu[0].t_s, worst_m = 0.0;
  int followed = 0;
  for (size_t i = 0; i < s.imu.size(); ++i) {
    while (j < s.ots.size() && s.ots[j].t_rx_s < s.imu[i].t_s) ekf.AddOtsFrame(s.ots[j++]);
    ekf.AddImu(s.imu[i]);
    const Pose cmd = live.Step(s.imu[i].t_s, ekf, O_T_M_des);
    if (i == 0) {
      EXPECT_TRUE(cmd.isApprox(W_T_M0));  // dt 0: no step
      continue;
    }
    TargetEstimate e = TargetEstimateFromEkf(ekf);
    e.age_s = 0.0;
    const Pose& expected = by_hand.Step(s.imu[i].t_s - last_t, e, O_T_M_des);
    last_t = s.imu[i].t_s;
    worst_m = std::max(worst_m, Distance(cmd, expected).translation_m);
    if (!by_hand.supervisor().holding()) ++followed;
    // The same sample again: the same command, nothing stepped.
    EXPECT_TRUE(live.Step(s.imu[i].t_s, ekf, O_T_M_des).isApprox(cmd, 1e-15));
  }
  EXPECT_EQ(worst_m, 0.0);
  EXPECT_GT(followed, 100);  // it followed the target, not only held
}

}  // namespace
}  // namespace mocomp
