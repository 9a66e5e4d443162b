#include "mocomp/core/quaternion_exp.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mocomp/core/random_vector.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

TEST(QuaternionExp, IsTheRotationOfExpSo3AndLogInvertsItFromZeroToPi) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {0.0, 1e-12, 1e-6, 1e-3, 0.5, 2.0, M_PI - 1e-6}) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d phi = angle * DrawVector<3>(u, rng).normalized();
      const Eigen::Quaterniond q = QuatExp(phi);
      EXPECT_NEAR(q.norm(), 1.0, 1e-12);
      EXPECT_LT((q.toRotationMatrix() - ExpSo3(phi)).norm(), 1e-13) << angle;
      EXPECT_LT((QuatLog(q) - phi).norm(), 1e-11) << angle;
      // -q is the same rotation: the same vector, not one of norm 2 pi - angle.
      const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
      EXPECT_LT((QuatLog(minus_q) - phi).norm(), 1e-11) << angle;
    }
  }
}

}  // namespace
}  // namespace mocomp
