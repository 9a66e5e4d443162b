#include "mocomp/calib/smoother_factors.h"

#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "mocomp/calib/quaternion_manifold.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Checks a cost function's Jacobians in the tangent spaces (J_ambient * PlusJacobian) against
// central differences of r(x [+] delta); manifolds[i] == nullptr: Euclidean block. Returns the
// largest error relative to the largest Jacobian entry of that block.
double WorstTangentJacobianError(const ceres::CostFunction& f, std::vector<double*> params,
                                 const std::vector<const ceres::Manifold*>& manifolds) {
  const int m = f.num_residuals();
  const auto& sizes = f.parameter_block_sizes();
  std::vector<RowMatrix> J;
  std::vector<double*> jac;
  for (int s : sizes) {
    J.emplace_back(m, s);
    jac.push_back(J.back().data());
  }
  Eigen::VectorXd r0(m);
  EXPECT_TRUE(f.Evaluate(params.data(), r0.data(), jac.data()));
  double worst = 0.0;
  for (size_t b = 0; b < params.size(); ++b) {
    const ceres::Manifold* man = manifolds[b];
    const int n = man ? man->TangentSize() : sizes[b];
    RowMatrix P = RowMatrix::Identity(sizes[b], n);
    if (man) man->PlusJacobian(params[b], P.data());
    const RowMatrix J_tangent = J[b] * P;
    RowMatrix J_numeric(m, n);
    const std::vector<double> x(params[b], params[b] + sizes[b]);
    const double h = 1e-6;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
      Eigen::VectorXd rp(m), rm(m);
      std::vector<double> xp(sizes[b]), xm(sizes[b]);
      d[k] = h;
      if (man)
        man->Plus(x.data(), d.data(), xp.data());
      else
        for (int i = 0; i < sizes[b]; ++i) xp[i] = x[i] + d[i];
      d[k] = -h;
      if (man)
        man->Plus(x.data(), d.data(), xm.data());
      else
        for (int i = 0; i < sizes[b]; ++i) xm[i] = x[i] + d[i];
      std::copy(xp.begin(), xp.end(), params[b]);
      f.Evaluate(params.data(), rp.data(), nullptr);
      std::copy(xm.begin(), xm.end(), params[b]);
      f.Evaluate(params.data(), rm.data(), nullptr);
      std::copy(x.begin(), x.end(), params[b]);
      J_numeric.col(k) = (rp - rm) / (2 * h);
    }
    const double scale = std::max(J_tangent.cwiseAbs().maxCoeff(), 1e-12);
    worst = std::max(worst, (J_tangent - J_numeric).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

EkfState RandomState(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  auto v = [&](double s) { return Eigen::Vector3d(s * n(*rng), s * n(*rng), s * n(*rng)); };
  EkfState x;
  x.W_p_U = v(0.5);
  x.W_q_U = Eigen::Quaterniond(ExpSo3(v(1.0)));
  x.W_v_U = v(0.3);
  x.U_b_a = v(0.05);
  x.U_b_w = v(0.005);
  return x;
}

ImuPreintegration SomePreintegration(const Eigen::Vector3d& b_a, const Eigen::Vector3d& b_w) {
  ImuPreintegration pre(8.7e-4, 2e-2, b_a, b_w);
  for (int k = 0; k < 9; ++k) {
    pre.Integrate(Eigen::Vector3d(0.8, -0.4 + 0.1 * k, 1.1), Eigen::Vector3d(1.0, 9.5, -0.3 * k),
                  0.002);
  }
  return pre;
}

TEST(PoseManifold, PlusMinusAndTheirJacobiansAgree) {
  std::mt19937_64 rng(3);
  PoseManifold M;
  for (int trial = 0; trial < 20; ++trial) {
    SmootherStateBlocks x;
    x.Set(RandomState(&rng));
    const double delta[6] = {0.01, -0.02, 0.03, 0.2, -0.1, 0.05};
    double y[7], back[6];
    M.Plus(x.pose, delta, y);
    M.Minus(y, x.pose, back);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(back[k], delta[k], 1e-12);
    Eigen::Matrix<double, 7, 6, Eigen::RowMajor> P, P_num;
    Eigen::Matrix<double, 6, 7, Eigen::RowMajor> Q;
    M.PlusJacobian(x.pose, P.data());
    M.MinusJacobian(x.pose, Q.data());
    EXPECT_LT((Q * P - Matrix6d::Identity()).norm(), 1e-12);
    for (int k = 0; k < 6; ++k) {
      double d[6] = {0, 0, 0, 0, 0, 0}, yp[7], ym[7];
      d[k] = 1e-7;
      M.Plus(x.pose, d, yp);
      d[k] = -1e-7;
      M.Plus(x.pose, d, ym);
      for (int i = 0; i < 7; ++i) P_num(i, k) = (yp[i] - ym[i]) / 2e-7;
    }
    EXPECT_LT((P - P_num).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(QuaternionManifold, IsTheRightPerturbationByTheFullAngleWithConsistentJacobians) {
  std::mt19937_64 rng(5);
  QuaternionManifold M;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond q(RandomState(&rng).W_q_U);
    const Eigen::Vector3d dtheta(0.2, -0.1, 0.05);
    Eigen::Quaterniond y;
    M.Plus(q.coeffs().data(), dtheta.data(), y.coeffs().data());
    // q [+] dtheta rotates by |dtheta| about dtheta in q's own frame.
    EXPECT_LT((y.toRotationMatrix() - q.toRotationMatrix() * ExpSo3(dtheta)).norm(), 1e-13);
    Eigen::Vector3d back;
    M.Minus(y.coeffs().data(), q.coeffs().data(), back.data());
    EXPECT_LT((back - dtheta).norm(), 1e-12);
    Eigen::Matrix<double, 4, 3, Eigen::RowMajor> P, P_num;
    Eigen::Matrix<double, 3, 4, Eigen::RowMajor> Q;
    M.PlusJacobian(q.coeffs().data(), P.data());
    M.MinusJacobian(q.coeffs().data(), Q.data());
    EXPECT_LT((Q * P - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      Eigen::Vector4d yp, ym;
      d[k] = 1e-7;
      M.Plus(q.coeffs().data(), d.data(), yp.data());
      d[k] = -1e-7;
      M.Plus(q.coeffs().data(), d.data(), ym.data());
      P_num.col(k) = (yp - ym) / 2e-7;
    }
    EXPECT_LT((P - P_num).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(SmootherFactors, TangentJacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(11);
  PoseManifold pose;
  for (int trial = 0; trial < 10; ++trial) {
    SmootherStateBlocks a, b;
    a.Set(RandomState(&rng));
    b.Set(RandomState(&rng));
    Eigen::Matrix3d C;
    C << 1e-8, 2e-9, 0, 2e-9, 2e-8, 1e-9, 0, 1e-9, 9e-8;
    std::unique_ptr<ceres::CostFunction> marker(
        MakeMarkerFactor({0.05, -0.02, 0.01}, {0.3, 0.1, 1.8}, C));
    // Away from the linearisation point, so that the bias correction is exercised.
    std::unique_ptr<ceres::CostFunction> imu(
        MakeImuFactor(SomePreintegration(a.Get().U_b_a + Eigen::Vector3d(0.01, 0, -0.02),
                                         a.Get().U_b_w + Eigen::Vector3d(0.001, -0.002, 0)),
                      {0.3, 9.7, 1.2}));
    std::unique_ptr<ceres::CostFunction> walk(MakeBiasWalkFactor(2e-4, 3.5e-5, 1.0 / 60));
    Eigen::Matrix<double, 15, 15> A = Eigen::Matrix<double, 15, 15>::Random();
    std::unique_ptr<ceres::CostFunction> prior(
        MakeStatePrior(A, Eigen::Matrix<double, 15, 1>::Random(), RandomState(&rng)));
    // Central differences with h = 1e-6 on these smooth residuals: ~1e-7 relative.
    const double tol = 1e-5;
    EXPECT_LT(WorstTangentJacobianError(*marker, {a.pose}, {&pose}), tol);
    EXPECT_LT(WorstTangentJacobianError(*imu, {a.pose, a.velocity, a.bias, b.pose, b.velocity},
                                        {&pose, nullptr, nullptr, &pose, nullptr}),
              tol);
    EXPECT_LT(WorstTangentJacobianError(*walk, {a.bias, b.bias}, {nullptr, nullptr}), tol);
    EXPECT_LT(
        WorstTangentJacobianError(*prior, {a.pose, a.velocity, a.bias}, {&pose, nullptr, nullptr}),
        tol);
  }
}

TEST(SmootherFactors, ImuResidualVanishesOnThePredictedState) {
  std::mt19937_64 rng(5);
  const Eigen::Vector3d W_g(0.3, 9.7, 1.2);
  SmootherStateBlocks a, b;
  const EkfState x = RandomState(&rng);
  a.Set(x);
  // Linearised at other biases: the first-order correction must be applied the same way by
  // Predict and by the residual.
  const ImuPreintegration pre = SomePreintegration(x.U_b_a + Eigen::Vector3d(0.01, 0, 0),
                                                   x.U_b_w - Eigen::Vector3d(0, 0.002, 0));
  b.Set(pre.Predict(x, W_g));
  std::unique_ptr<ceres::CostFunction> imu(MakeImuFactor(pre, W_g));
  const double* params[5] = {a.pose, a.velocity, a.bias, b.pose, b.velocity};
  double r[9];
  ASSERT_TRUE(imu->Evaluate(params, r, nullptr));
  // Whitened: residuals are in sigmas; 1e-5 sigma is round-off of the 1e-6 m scale.
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-5);
}

// The smoother's IMU factor has its Jacobians by hand; the target calibration's (gravity as a
// parameter) is differentiated automatically from the same residual. Both must agree.
TEST(SmootherFactors, ImuFactorAgreesWithTheGravityParameterFactor) {
  std::mt19937_64 rng(17);
  PoseManifold pose;
  for (int trial = 0; trial < 10; ++trial) {
    SmootherStateBlocks a, b;
    a.Set(RandomState(&rng));
    b.Set(RandomState(&rng));
    double W_g[3] = {0.3, 9.7, 1.2};
    const ImuPreintegration pre =
        SomePreintegration(a.Get().U_b_a + Eigen::Vector3d(0.02, 0, 0),
                           a.Get().U_b_w + Eigen::Vector3d(0, 0.003, -0.001));
    std::unique_ptr<ceres::CostFunction> imu(
        MakeImuFactor(pre, Eigen::Vector3d(W_g[0], W_g[1], W_g[2])));
    std::unique_ptr<ceres::CostFunction> gravity(MakeImuGravityFactor(pre));
    const double* p5[5] = {a.pose, a.velocity, a.bias, b.pose, b.velocity};
    const double* p6[6] = {a.pose, a.velocity, a.bias, b.pose, b.velocity, W_g};
    std::vector<RowMatrix> J5, J6;
    std::vector<double*> j5, j6;
    for (int s : {7, 3, 6, 7, 3, 3}) {
      J5.emplace_back(9, s);
      J6.emplace_back(9, s);
    }
    for (int k = 0; k < 6; ++k) {
      if (k < 5) j5.push_back(J5[k].data());
      j6.push_back(J6[k].data());
    }
    Eigen::Matrix<double, 9, 1> r5, r6;
    ASSERT_TRUE(imu->Evaluate(p5, r5.data(), j5.data()));
    ASSERT_TRUE(gravity->Evaluate(p6, r6.data(), j6.data()));
    EXPECT_LT((r5 - r6).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, r6.cwiseAbs().maxCoeff()));
    // Ambient Jacobians differ (any J + N with N PlusJacobian = 0 is as good); the tangent
    // ones must not.
    for (int k = 0; k < 5; ++k) {
      RowMatrix P = RowMatrix::Identity(J5[k].cols(), J5[k].cols());
      if (k == 0 || k == 3) {
        P.resize(7, 6);
        pose.PlusJacobian(k == 0 ? a.pose : b.pose, P.data());
      }
      const RowMatrix d = J5[k] * P - J6[k] * P;
      EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-7 * std::max(1.0, (J6[k] * P).cwiseAbs().maxCoeff()))
          << "block " << k;
    }
  }
}

}  // namespace
}  // namespace mocomp::calib
