#include "mocomp/core/serial_chain.h"

#include <random>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

// An independent product Rz(theta) Tz(d) Tx(a) Rx(alpha) from Eigen's own transforms.
Pose IndependentDh(const DhJoint& j, double q) {
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T.rotate(Eigen::AngleAxisd(q + j.theta_offset_rad, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, j.d_m));
  T.translate(Eigen::Vector3d(j.a_m, 0, 0));
  T.rotate(Eigen::AngleAxisd(j.alpha_rad, Eigen::Vector3d::UnitX()));
  Pose P = Pose::Identity();
  P.matrix() = T.matrix();
  return P;
}

TEST(SerialChain, ForwardKinematicsMatchesAnIndependentDhProduct) {
  const SerialChain chain(testing::MiroLikeDh());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(7);
    Pose expected = Pose::Identity();
    for (int i = 0; i < 7; ++i) {
      q[i] = u(rng);
      expected = expected * IndependentDh(chain.joints()[i], q[i]);
    }
    EXPECT_TRUE(testing::IsNearPose(chain.ForwardKinematics(q), expected, 1e-14, 1e-14));
  }
}

TEST(SerialChain, StretchedArmReachesTheSumOfItsLinks) {
  std::vector<DhJoint> joints = testing::MiroLikeDh();
  for (auto& j : joints) j.a_m = j.theta_offset_rad = 0.0;
  const SerialChain chain(joints);
  const Pose T = chain.ForwardKinematics(JointVector::Zero(7));
  EXPECT_NEAR(T.translation().norm(), 0.3105 + 0.4 + 0.39 + 0.078, 1e-12);
}

TEST(SerialChain, GeometricJacobianMatchesFiniteDifferences) {
  const SerialChain chain(testing::MiroLikeDh());
  JointVector q(7);
  q << 0.3, -0.5, 0.7, 1.1, -0.4, 0.9, 0.2;
  Jacobian J;
  chain.GeometricJacobian(q, &J);
  const Pose T0 = chain.ForwardKinematics(q);
  const double h = 1e-7;
  for (int i = 0; i < 7; ++i) {
    JointVector qh = q;
    qh[i] += h;
    const Pose T1 = chain.ForwardKinematics(qh);
    const Eigen::Vector3d v = (T1.translation() - T0.translation()) / h;
    // Spatial angular velocity: R1 R0^T = Exp(w h).
    const Eigen::Vector3d w = LogSo3(T1.linear() * T0.linear().transpose()) / h;
    EXPECT_NEAR((v - J.col(i).head<3>()).norm(), 0.0, 1e-6) << "joint " << i + 1;
    EXPECT_NEAR((w - J.col(i).tail<3>()).norm(), 0.0, 1e-6) << "joint " << i + 1;
  }
}

TEST(SerialChain, RejectsBadParameters) {
  std::vector<DhJoint> joints = testing::MiroLikeDh();
  joints[2].d_m = std::nan("");
  EXPECT_THROW(SerialChain{joints}, std::invalid_argument);
  joints = testing::MiroLikeDh();
  joints[0].q_min_rad = joints[0].q_max_rad;
  EXPECT_THROW(SerialChain{joints}, std::invalid_argument);
  EXPECT_THROW(SerialChain{std::vector<DhJoint>{}}, std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
