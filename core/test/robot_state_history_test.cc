#include "mocomp/core/robot_state_history.h"

#include <gtest/gtest.h>

namespace mocomp {
namespace {

TEST(RobotStateHistory, InterpolatesLinearlyBetweenStates) {
  RobotStateHistory h(10, 2);
  for (int k = 0; k < 5; ++k) {
    JointVector q(2);
    q << k, -2.0 * k;
    ASSERT_TRUE(h.Push(0.1 * k, q));
  }
  JointVector q;
  ASSERT_TRUE(h.Interpolate(0.25, &q));
  EXPECT_NEAR(q[0], 2.5, 1e-12);
  EXPECT_NEAR(q[1], -5.0, 1e-12);
  ASSERT_TRUE(h.Interpolate(0.4, &q));
  EXPECT_NEAR(q[0], 4.0, 1e-12);
}

TEST(RobotStateHistory, ForgetsTheOldestStatesWhenFull) {
  RobotStateHistory h(3, 1);
  for (int k = 0; k < 5; ++k) h.Push(k, JointVector::Constant(1, k));
  EXPECT_EQ(h.size(), 3);
  EXPECT_DOUBLE_EQ(h.oldest_time(), 2.0);
  JointVector q;
  EXPECT_FALSE(h.Interpolate(1.5, &q));
  EXPECT_TRUE(h.Interpolate(2.5, &q));
  EXPECT_NEAR(q[0], 2.5, 1e-12);
}

TEST(RobotStateHistory, RejectsTimeGoingBackwardsAndNaN) {
  RobotStateHistory h(4, 1);
  EXPECT_TRUE(h.Push(1.0, JointVector::Zero(1)));
  EXPECT_FALSE(h.Push(1.0, JointVector::Zero(1)));
  EXPECT_FALSE(h.Push(0.5, JointVector::Zero(1)));
  EXPECT_FALSE(h.Push(2.0, JointVector::Constant(1, std::nan(""))));
  EXPECT_FALSE(h.Push(std::nan(""), JointVector::Zero(1)));
  EXPECT_EQ(h.size(), 1);
  JointVector q;
  EXPECT_FALSE(h.Interpolate(std::nan(""), &q));
  EXPECT_FALSE(h.Interpolate(3.0, &q));
}

}  // namespace
}  // namespace mocomp
