#include "mocomp/sim/sea_arm.h"

#include <random>

#include <gtest/gtest.h>

#include "mocomp/sim/kinematic_errors.h"
#include "mocomp_testing.h"

namespace mocomp::sim {
namespace {

TEST(SeaArm, BulletLinksMatchTheDhChainOfTheTrueArm) {
  std::mt19937_64 rng(3);
  KinematicErrorOptions big;
  big.joint_offset_sigma_rad = 0.2;  // large offsets exercise the frame bookkeeping
  big.dh_length_sigma_m = 0.01;
  const ArmModel arm = PerturbArm(ArmModel::MiroLike(), big, &rng);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    JointVector q(7);
    for (int i = 0; i < 7; ++i) q[i] = u(rng);
    SeaArm sea(arm, q, 1.0 / 3000.0);
    EXPECT_TRUE(testing::IsNearPose(sea.BulletHandPose(), arm.Chain().ForwardKinematics(q), 1e-9,
                                    1e-9));
  }
}

}  // namespace
}  // namespace mocomp::sim
