#include "mocomp/core/safety_supervisor.h"

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

constexpr double kDt = 1.0 / 3000.0;

SafetySupervisor::TargetStatus Good() {
  SafetySupervisor::TargetStatus s;
  s.initialised = true;
  s.time_since_frame_s = 0.01;
  s.sigma_p_m = 0.3e-3;
  return s;
}

// Runs `seconds` with a goal moving at v (m/s) along x from x0, and checks the bounds of the
// command on every cycle.
void RunGoal(SafetySupervisor* sup, double seconds, double x0, double v,
         const SafetySupervisor::TargetStatus& status, const SafetySupervisorOptions& o,
         double* t, double* max_accel) {
  Vector6d last = sup->twist();
  for (int k = 0; k < static_cast<int>(seconds / kDt); ++k, *t += kDt) {
    const Pose goal = MakePose({x0 + v * *t, 0.0, 0.0});
    sup->Step(kDt, goal, goal, status);
    const Vector6d& V = sup->twist();
    ASSERT_LE(V.head<3>().norm(), o.max_speed_mps + 1e-9);
    const double a = (V.head<3>() - last.head<3>()).norm() / kDt;
    ASSERT_LE(a, o.max_accel_mps2 + 1e-6);
    *max_accel = std::max(*max_accel, a);
    last = V;
  }
}

TEST(SafetySupervisor, FollowsAMovingGoalWithoutLag) {
  SafetySupervisorOptions o;
  SafetySupervisor sup(o);
  sup.Reset(Pose::Identity());
  double t = 0.0, a = 0.0;
  RunGoal(&sup, 2.0, 0.0, 0.1, Good(), o, &t, &a);
  EXPECT_FALSE(sup.holding());
  // Within one cycle of motion (33 um at 0.1 m/s) of the goal, at the goal's speed.
  EXPECT_NEAR(sup.command().translation().x(), 0.1 * (t - kDt), 0.1 * kDt + 1e-9);
  EXPECT_NEAR(sup.twist()[0], 0.1, 1e-6);
}

TEST(SafetySupervisor, HoldsAtBoundedDecelerationAndResumesSmoothly) {
  SafetySupervisorOptions o;
  SafetySupervisor sup(o);
  sup.Reset(Pose::Identity());
  double t = 0.0, a = 0.0;
  RunGoal(&sup, 1.0, 0.0, 0.2, Good(), o, &t, &a);
  SafetySupervisor::TargetStatus lost = Good();
  lost.time_since_frame_s = 1.0;  // no target frame for a second
  RunGoal(&sup, 0.5, 0.0, 0.2, lost, o, &t, &a);
  EXPECT_TRUE(sup.holding());
  EXPECT_EQ(sup.reason(), HoldReason::kNoFrames);
  EXPECT_LT(sup.twist().head<3>().norm(), 1e-9) << "it must have come to rest";
  // The goal has run 0.1 m ahead; resuming catches up at the bounds, without a step.
  RunGoal(&sup, 3.0, 0.0, 0.2, Good(), o, &t, &a);
  EXPECT_FALSE(sup.holding());
  EXPECT_EQ(sup.holds(), 1);
  EXPECT_NEAR(sup.command().translation().x(), 0.2 * (t - kDt), 1e-4);
}

TEST(SafetySupervisor, HoldsForEachUntrustworthyTarget) {
  SafetySupervisorOptions o;
  o.W_workspace_center = Eigen::Vector3d::Zero();
  o.workspace_half_extent_m = Eigen::Vector3d::Constant(0.2);
  const Pose here = MakePose({0.05, 0.0, 0.0});
  auto reason_for = [&](const SafetySupervisor::TargetStatus& s, const Pose& goal,
                        const Pose& raw) {
    SafetySupervisor sup(o);
    sup.Reset(here);
    // It starts holding (no target yet) and follows once the target has been good for 0.2 s.
    for (int k = 0; k < 700; ++k) sup.Step(kDt, here, here, Good());
    EXPECT_FALSE(sup.holding());
    sup.Step(kDt, goal, raw, s);
    return sup.reason();
  };
  SafetySupervisor::TargetStatus s = Good();
  EXPECT_EQ(reason_for(s, here, here), HoldReason::kNone);
  s.initialised = false;
  EXPECT_EQ(reason_for(s, here, here), HoldReason::kNotInitialised);
  s = Good();
  s.sigma_p_m = 5e-3;
  EXPECT_EQ(reason_for(s, here, here), HoldReason::kCovariance);
  s = Good();
  s.age_s = 0.2;  // no IMU sample for 0.2 s: the estimate stands still
  EXPECT_EQ(reason_for(s, here, here), HoldReason::kStaleEstimate);
  s.age_s = -0.1;  // stamped 0.1 s ahead of now: the IMU's clock jumped
  EXPECT_EQ(reason_for(s, here, here), HoldReason::kStaleEstimate);
  s.age_s = std::nan("");
  EXPECT_EQ(reason_for(s, here, here), HoldReason::kStaleEstimate);
  EXPECT_EQ(reason_for(Good(), here, MakePose({0.07, 0.0, 0.0})), HoldReason::kImplausibleJump);
  // The workspace is checked on the (smoothed) goal, the jump on the raw desired pose.
  EXPECT_EQ(reason_for(Good(), MakePose({0.25, 0.0, 0.0}), here), HoldReason::kWorkspace);
  Pose nan_pose = here;
  nan_pose.translation().y() = std::nan("");
  EXPECT_EQ(reason_for(Good(), nan_pose, nan_pose), HoldReason::kImplausibleJump);
}

}  // namespace
}  // namespace mocomp
