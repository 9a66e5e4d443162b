#include "mocomp/core/differential_ik.h"

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

TEST(DifferentialIk, ConvergesToAReachablePose) {
  const SerialChain chain(testing::MiroLikeDh());
  const JointVector q0 = testing::MidPosture();
  JointVector q_goal = q0;
  q_goal << 0.4, 0.3, 0.2, -1.0, 0.3, 0.8, -0.2;
  const Pose target = chain.ForwardKinematics(q_goal);
  DifferentialIk ik(chain, DifferentialIkOptions());
  ik.Reset(q0);
  DifferentialIkStatus status;
  for (int k = 0; k < 3000; ++k) status = ik.Step(target, q0, 1.0 / 3000.0);
  EXPECT_TRUE(testing::IsNearPose(chain.ForwardKinematics(ik.q()), target, 1e-9, 1e-9));
  EXPECT_TRUE(chain.WithinLimits(ik.q()));
}

TEST(DifferentialIk, TracksAMovingTargetWithinOneCycle) {
  const SerialChain chain(testing::MiroLikeDh());
  const JointVector q0 = testing::MidPosture();
  const Pose start = chain.ForwardKinematics(q0);
  DifferentialIk ik(chain, DifferentialIkOptions());
  ik.Reset(q0);
  const double dt = 1.0 / 3000.0;
  double worst = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    Pose target = start;
    target.translation().y() += 0.1 * k * dt;  // 0.1 m/s
    ik.Step(target, q0, dt);
    worst = std::max(worst, Distance(chain.ForwardKinematics(ik.q()), target).translation_m);
  }
  // Full-gain DLS: the remaining error is second order in the step (33 um per cycle).
  EXPECT_LT(worst, 1e-6);
}

TEST(DifferentialIk, NullSpacePostureTaskDoesNotMoveTheHand) {
  const SerialChain chain(testing::MiroLikeDh());
  const JointVector q0 = testing::MidPosture();
  const Pose target = chain.ForwardKinematics(q0);
  JointVector posture = q0;
  posture[2] += 0.5;  // the elbow angle of a redundant arm
  DifferentialIk ik(chain, DifferentialIkOptions());
  ik.Reset(q0);
  for (int k = 0; k < 3000; ++k) ik.Step(target, posture, 1.0 / 3000.0);
  EXPECT_TRUE(testing::IsNearPose(chain.ForwardKinematics(ik.q()), target, 1e-7, 1e-7));
  EXPECT_GT(std::abs(ik.q()[2] - q0[2]), 0.1) << "the null-space task did nothing";
}

TEST(DifferentialIk, StaysWithinJointLimitsForAnUnreachableTarget) {
  const SerialChain chain(testing::MiroLikeDh());
  const JointVector q0 = testing::MidPosture();
  Pose far = chain.ForwardKinematics(q0);
  far.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  DifferentialIk ik(chain, DifferentialIkOptions());
  ik.Reset(q0);
  for (int k = 0; k < 6000; ++k) {
    const DifferentialIkStatus s = ik.Step(far, q0, 1.0 / 3000.0);
    ASSERT_TRUE(ik.q().allFinite());
    ASSERT_LE(ik.qdot().cwiseAbs().maxCoeff(), DifferentialIkOptions().max_joint_speed_rad_s + 1e-9);
    (void)s;
  }
  EXPECT_TRUE(chain.WithinLimits(ik.q()));
}

TEST(DifferentialIk, HoldsOnANonFiniteTarget) {
  const SerialChain chain(testing::MiroLikeDh());
  DifferentialIk ik(chain, DifferentialIkOptions());
  ik.Reset(testing::MidPosture());
  Pose bad = Pose::Identity();
  bad.translation().x() = std::nan("");
  ik.Step(bad, testing::MidPosture(), 1.0 / 3000.0);
  EXPECT_TRUE(ik.q().isApprox(testing::MidPosture()));
  EXPECT_EQ(ik.qdot().norm(), 0.0);
}

TEST(DifferentialIkOptions, RejectsInvalidValues) {
  DifferentialIkOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.task_gain = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("task_gain"), std::string::npos);
  EXPECT_THROW(DifferentialIk(SerialChain(testing::MiroLikeDh()), o), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
