#include "mocomp/core/se3.h"

#include <random>

#include <gtest/gtest.h>

#include "mocomp/core/random_vector.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

using testing::IsNearPose;
using testing::RandomPose;

TEST(So3, ExpLogRoundTripFromZeroToPi) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {0.0, 1e-9, 1e-6, 1e-3, 0.5, 2.0, M_PI - 1e-6, M_PI}) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d axis = DrawVector<3>(u, rng).normalized();
      const Eigen::Vector3d phi = angle * axis;
      const Eigen::Matrix3d R = ExpSo3(phi);
      EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
      const Eigen::Matrix3d R_ref = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      EXPECT_NEAR((R - R_ref).norm(), 0.0, 1e-13);
      // Near pi the rotation vector is defined up to sign; compare rotations.
      EXPECT_NEAR((ExpSo3(LogSo3(R)) - R).norm(), 0.0, 1e-12) << "angle " << angle;
      if (angle < M_PI - 1e-3) {
        EXPECT_NEAR((LogSo3(R) - phi).norm(), 0.0, 1e-12);
      }
    }
  }
}

TEST(Se3, ExpLogRoundTrip) {
  std::mt19937_64 rng(2);
  for (int k = 0; k < 100; ++k) {
    const Pose T = RandomPose(&rng, 2.0);
    EXPECT_TRUE(IsNearPose(ExpSe3(LogSe3(T)), T, 1e-12, 1e-12));
  }
  std::normal_distribution<double> n(0.0, 0.5);
  for (int k = 0; k < 100; ++k) {
    Vector6d xi;
    for (int i = 0; i < 6; ++i) xi[i] = n(rng);
    EXPECT_NEAR((LogSe3(ExpSe3(xi)) - xi).norm(), 0.0, 1e-12);
  }
}

TEST(So3, RightJacobianMatchesFiniteDifferences) {
  const Eigen::Vector3d phi(0.3, -0.7, 1.1);
  const Eigen::Matrix3d Jr = RightJacobianSo3(phi);
  const double h = 1e-7;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
    // Exp(phi)^-1 Exp(phi + d) = Exp(Jr d).
    const Eigen::Vector3d col = LogSo3(ExpSo3(phi).transpose() * ExpSo3(phi + d)) / h;
    EXPECT_NEAR((col - Jr.col(i)).norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR((RightJacobianInverseSo3(phi) * Jr - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(Se3, AdjointMovesTangentVectorsAcrossThePose) {
  std::mt19937_64 rng(4);
  const Pose T = RandomPose(&rng);
  Vector6d xi;
  xi << 0.1, -0.2, 0.3, 0.05, 0.4, -0.1;
  EXPECT_TRUE(IsNearPose(T * ExpSe3(xi), ExpSe3(Adjoint(T) * xi) * T, 1e-12, 1e-12));
}

TEST(Se3, InterpolateFollowsTheGeodesic) {
  std::mt19937_64 rng(5);
  const Pose A = RandomPose(&rng), B = RandomPose(&rng);
  EXPECT_TRUE(IsNearPose(Interpolate(A, B, 0.0), A, 1e-12, 1e-12));
  EXPECT_TRUE(IsNearPose(Interpolate(A, B, 1.0), B, 1e-12, 1e-12));
  // Halfway twice is the whole way.
  const Pose mid = Interpolate(A, B, 0.5);
  EXPECT_TRUE(IsNearPose(mid * (Inverse(A) * mid), B, 1e-12, 1e-12));
  EXPECT_TRUE(IsNearPose(Inverse(A) * A, Pose::Identity(), 1e-15, 1e-15));
}

}  // namespace
}  // namespace mocomp
