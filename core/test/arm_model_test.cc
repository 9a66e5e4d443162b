#include "mocomp/core/arm_model.h"

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp {
namespace {

TEST(ArmModel, MiroLikeIsTheArmOfTheDesign) {
  const ArmModel arm = ArmModel::MiroLike();
  EXPECT_NO_THROW(arm.Validate());
  ASSERT_EQ(arm.num_joints(), 7);
  double mass = 0.0;
  for (const auto& l : arm.links) mass += l.mass_kg;
  EXPECT_NEAR(mass, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(arm.dh[2].d_m, 0.400);
  EXPECT_NEAR(arm.dh[1].q_max_rad, 120.0 * M_PI / 180.0, 1e-12);
}

TEST(GravityModel, TorquesMatchTheChangeOfPotentialEnergy) {
  const ArmModel arm = ArmModel::MiroLike();
  const GravityModel g(arm);
  JointVector q(7);
  q << 0.3, 0.7, -0.4, -1.1, 0.5, 0.9, 0.2;
  // g(q) = dV/dq with V = -sum m_i g . p_com_i; V from the torques' own frames is not
  // available, so compare with the work done: V(q + h e_j) - V(q) = h g_j.
  auto potential = [&](const JointVector& qq) {
    SerialChain::Frames F;
    arm.Chain().AllFrames(qq, &F);
    double V = 0.0;
    for (int i = 0; i < 7; ++i) {
      const Eigen::Vector3d p =
          F[i].translation() + F[i].linear() * Eigen::AngleAxisd(qq[i], Eigen::Vector3d::UnitZ()) *
                                   arm.links[i].L_p_com_m;
      V -= arm.links[i].mass_kg * arm.B_g_mps2.dot(p);
    }
    return V;
  };
  const JointVector tau = g.Torques(q);
  for (int j = 0; j < 7; ++j) {
    JointVector qp = q, qm = q;
    qp[j] += 1e-6;
    qm[j] -= 1e-6;
    EXPECT_NEAR((potential(qp) - potential(qm)) / 2e-6, tau[j], 1e-6) << "joint " << j + 1;
  }
}

TEST(ArmModel, ValidateNamesTheBadEntry) {
  ArmModel arm = ArmModel::MiroLike();
  arm.stiffness_nm_per_rad[3] = -1.0;
  const std::string e = testing::InvalidArgumentMessage([&] { arm.Validate(); });
  EXPECT_NE(e.find("joint 4 stiffness"), std::string::npos) << e;
}

}  // namespace
}  // namespace mocomp
