#include "mocomp/sim/joint_controller.h"

#include <gtest/gtest.h>

#include "mocomp/sim/sea_arm.h"

namespace mocomp::sim {
namespace {

constexpr double kDt = 1.0 / 3000.0;

JointVector Mid() {
  JointVector q(7);
  q << 0.17, 0.6, 0.0, -1.3, 0.0, 1.0, 0.0;
  return q;
}

TEST(JointController, HoldsTheArmStillAgainstGravity) {
  const ArmModel arm = ArmModel::MiroLike();
  SeaArm sea(arm, Mid(), kDt);
  JointController c(arm, JointControllerGains::Tuned(arm), kDt);
  const JointVector zero = JointVector::Zero(7);
  for (int k = 0; k < 3000; ++k) {
    sea.Step(c.Update(Mid(), zero, sea.theta(), sea.theta_dot(), sea.tau()));
  }
  EXPECT_LT((sea.q() - Mid()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(sea.qdot().cwiseAbs().maxCoeff(), 1e-5);
}

TEST(JointController, StepResponseIsFastAndWellDamped) {
  const ArmModel arm = ArmModel::MiroLike();
  SeaArm sea(arm, Mid(), kDt);
  JointController c(arm, JointControllerGains::Tuned(arm), kDt);
  JointVector goal = Mid();
  goal.array() += 0.01;  // 10 mrad on every joint at once
  const JointVector zero = JointVector::Zero(7);
  double overshoot = 0.0;
  double t_90 = -1.0;
  for (int k = 0; k < 3000; ++k) {
    sea.Step(c.Update(goal, zero, sea.theta(), sea.theta_dot(), sea.tau()));
    const JointVector e = sea.q() - goal;
    overshoot = std::max(overshoot, e.maxCoeff());
    if (t_90 < 0.0 && e.cwiseAbs().maxCoeff() < 0.001) t_90 = (k + 1) * kDt;
  }
  // Fast: 90 percent of the step on every joint within 0.1 s (a rigid second-order loop at
  // the 8 Hz design bandwidth and zeta 0.9 needs 60 ms; the springs add some lag).
  // Well damped: overshoot below 10 percent, within 1 percent of the step after 1 s.
  EXPECT_GT(t_90, 0.0);
  EXPECT_LT(t_90, 0.1);
  EXPECT_LT(overshoot, 0.001);
  EXPECT_LT((sea.q() - goal).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(JointControllerGains, RejectsWrongSizes) {
  const ArmModel arm = ArmModel::MiroLike();
  JointControllerGains g = JointControllerGains::Tuned(arm);
  g.kp.pop_back();
  std::string why;
  EXPECT_FALSE(g.IsValid(7, &why));
  EXPECT_THROW(JointController(arm, g, kDt), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp::sim
