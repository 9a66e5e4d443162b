#include "mocomp/calib/marker_residual.h"

#include <memory>
#include <vector>

#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

TEST(MarkerResidual, JetJacobianMatchesCentralDifferences) {
  const Pose B_T_H = MakePose({0.3, -0.2, 0.9}, {0.4, -0.7, 1.1});
  const Eigen::Vector3d M_p(0.04, -0.03, 0.02), W_p(0.5, 0.6, 1.7);
  Eigen::Matrix3d S;
  S << 1e4, 0, 0, 0, 5e3, 0, 0, 0, 3e3;
  std::unique_ptr<ceres::CostFunction> autodiff(MarkerResidual::Create(B_T_H, M_p, W_p, S));
  std::unique_ptr<ceres::CostFunction> numeric(
      new ceres::NumericDiffCostFunction<MarkerResidual, ceres::CENTRAL, 3, 4, 3, 4, 3>(
          new MarkerResidual(B_T_H, M_p, W_p, S)));
  const Eigen::Quaterniond q1 = Eigen::Quaterniond(ExpSo3({0.3, 0.2, -0.5})),
                           q2 = Eigen::Quaterniond(ExpSo3({-0.1, 0.6, 0.2}));
  double W_q_B[4] = {q1.x(), q1.y(), q1.z(), q1.w()}, W_p_B[3] = {0.1, 0.5, 1.8};
  double H_q_M[4] = {q2.x(), q2.y(), q2.z(), q2.w()}, H_p_M[3] = {0.0, 0.01, 0.1};
  const double* params[4] = {W_q_B, W_p_B, H_q_M, H_p_M};
  const int sizes[4] = {4, 3, 4, 3};
  double ra[3], rn[3];
  double ja[4][12], jn[4][12];
  double* JA[4] = {ja[0], ja[1], ja[2], ja[3]};
  double* JN[4] = {jn[0], jn[1], jn[2], jn[3]};
  ASSERT_TRUE(autodiff->Evaluate(params, ra, JA));
  ASSERT_TRUE(numeric->Evaluate(params, rn, JN));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(ra[k], rn[k], 1e-9);
  for (int b = 0; b < 4; ++b) {
    for (int e = 0; e < 3 * sizes[b]; ++e) {
      // Entries are of order S ~ 1e4 per metre; central differences are good to ~1e-6 of that.
      EXPECT_NEAR(ja[b][e], jn[b][e], 1e-3) << "block " << b << " entry " << e;
    }
  }
}

TEST(KinematicMarkerResidual, JetJacobianMatchesCentralDifferences) {
  std::vector<DhJoint> chain;
  const double d[3] = {0.31, 0.4, 0.39}, alpha[3] = {M_PI / 2, -M_PI / 2, 0.0};
  for (int i = 0; i < 3; ++i) chain.push_back(DhJoint{0.01 * i, alpha[i], d[i], 0.02, -3.0, 3.0});
  JointVector q(3);
  q << 0.3, -0.7, 1.1;
  Eigen::Matrix3d S;
  S << 1e4, 0, 0, 0, 5e3, 0, 0, 0, 3e3;
  const Eigen::Vector3d M_p(0.04, -0.03, 0.02), W_p(0.5, 0.6, 1.7);
  std::unique_ptr<ceres::CostFunction> autodiff(
      KinematicMarkerResidual::Create(chain, q, M_p, W_p, S));
  auto* numeric =
      new ceres::DynamicNumericDiffCostFunction<KinematicMarkerResidual, ceres::CENTRAL>(
          new KinematicMarkerResidual(chain, q, M_p, W_p, S));
  for (int size : {4, 3, 4, 3, 12}) numeric->AddParameterBlock(size);
  numeric->SetNumResiduals(3);
  std::unique_ptr<ceres::CostFunction> numeric_owner(numeric);
  const Eigen::Quaterniond q1 = Eigen::Quaterniond(ExpSo3({0.3, 0.2, -0.5})),
                           q2 = Eigen::Quaterniond(ExpSo3({-0.1, 0.6, 0.2}));
  double W_q_B[4] = {q1.x(), q1.y(), q1.z(), q1.w()}, W_p_B[3] = {0.1, 0.5, 1.8};
  double H_q_M[4] = {q2.x(), q2.y(), q2.z(), q2.w()}, H_p_M[3] = {0.0, 0.01, 0.1};
  double dh[12] = {1e-4, -2e-4, 3e-4, 1e-3, -5e-4, 2e-4, 1e-4, -1e-3, 2e-4, 1e-4, -3e-4, 5e-4};
  const double* params[5] = {W_q_B, W_p_B, H_q_M, H_p_M, dh};
  const int sizes[5] = {4, 3, 4, 3, 12};
  double ra[3], rn[3];
  std::vector<std::vector<double>> ja(5), jn(5);
  double* JA[5];
  double* JN[5];
  for (int b = 0; b < 5; ++b) {
    ja[b].resize(3 * sizes[b]);
    jn[b].resize(3 * sizes[b]);
    JA[b] = ja[b].data();
    JN[b] = jn[b].data();
  }
  ASSERT_TRUE(autodiff->Evaluate(params, ra, JA));
  ASSERT_TRUE(numeric->Evaluate(params, rn, JN));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(ra[k], rn[k], 1e-9);
  for (int b = 0; b < 5; ++b) {
    for (int e = 0; e < 3 * sizes[b]; ++e) {
      EXPECT_NEAR(ja[b][e], jn[b][e], 1e-3) << "block " << b << " entry " << e;
    }
  }
}

}  // namespace
}  // namespace mocomp::calib
