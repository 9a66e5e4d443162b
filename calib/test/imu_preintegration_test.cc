#include "mocomp/calib/imu_preintegration.h"

#include <random>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

// A smooth, fast motion sampled at 500 Hz (not aligned with the states' times below).
std::vector<ImuSample> SmoothSamples(double t0, double t1) {
  std::vector<ImuSample> imu;
  for (double t = t0; t <= t1 + 1e-12; t += 0.002) {
    ImuSample s;
    s.t_s = t;
    s.U_w =
        Eigen::Vector3d(1.5 * std::sin(3 * t), -0.8 * std::cos(2 * t), 0.6 + 0.4 * std::sin(5 * t));
    s.U_a = Eigen::Vector3d(2.0 * std::cos(4 * t), 9.0 + std::sin(t), -1.5 * std::sin(6 * t));
    imu.push_back(s);
  }
  return imu;
}

EkfState SomeState() {
  EkfState x;
  x.W_p_U = {0.1, -0.2, 1.9};
  x.W_q_U = Eigen::Quaterniond(ExpSo3({0.3, -1.2, 0.5}));
  x.W_v_U = {0.2, 0.05, -0.1};
  x.U_b_a = {0.02, -0.01, 0.03};
  x.U_b_w = {0.002, 0.001, -0.003};
  return x;
}

TEST(ImuPreintegration, PredictsWhatTheEkfPropagationIntegrates) {
  const std::vector<ImuSample> imu = SmoothSamples(0.0, 1.0);
  const Eigen::Vector3d W_g(0.3, 9.7, 1.2);
  const EkfState x0 = SomeState();
  // States at times between the samples: both ends are interpolated.
  const double t0 = 0.1031, t1 = 0.4517;
  ImuPreintegration pre(1e-3, 1e-2, x0.U_b_a, x0.U_b_w);
  ASSERT_TRUE(PreintegrateBetween(imu, t0, t1, &pre));
  EXPECT_NEAR(pre.dt_s(), t1 - t0, 1e-12);
  const EkfState predicted = pre.Predict(x0, W_g);

  // Direct integration, step by step, with the EKF's process model.
  auto inputs_at = [&](double t, Eigen::Vector3d* w, Eigen::Vector3d* a) {
    size_t k = 0;
    while (imu[k + 1].t_s < t) ++k;
    const double s = (t - imu[k].t_s) / (imu[k + 1].t_s - imu[k].t_s);
    *w = imu[k].U_w + s * (imu[k + 1].U_w - imu[k].U_w);
    *a = imu[k].U_a + s * (imu[k + 1].U_a - imu[k].U_a);
  };
  std::vector<double> times{t0};
  for (const ImuSample& s : imu) {
    if (s.t_s > t0 && s.t_s < t1) times.push_back(s.t_s);
  }
  times.push_back(t1);
  EkfState x = x0;
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    Eigen::Vector3d w0, a0, w1, a1;
    inputs_at(times[k], &w0, &a0);
    inputs_at(times[k + 1], &w1, &a1);
    EkfState next;
    PropagateNominal(x, 0.5 * (w0 + w1), 0.5 * (a0 + a1), times[k + 1] - times[k], W_g,
                     AccelerationModel::kImuInput, &next);
    x = next;
  }
  EXPECT_LT((predicted.W_p_U - x.W_p_U).norm(), 1e-10);
  EXPECT_LT((predicted.W_v_U - x.W_v_U).norm(), 1e-10);
  EXPECT_LT(x.W_q_U.angularDistance(predicted.W_q_U), 1e-10);
}

TEST(ImuPreintegration, BiasJacobiansMatchFiniteDifferences) {
  const std::vector<ImuSample> imu = SmoothSamples(0.0, 0.5);
  const Eigen::Vector3d b_a(0.02, -0.01, 0.03), b_w(0.002, 0.001, -0.003);
  ImuPreintegration pre(1e-3, 1e-2, b_a, b_w);
  ASSERT_TRUE(PreintegrateBetween(imu, 0.011, 0.25, &pre));
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * h;
    ImuPreintegration pa_p(1e-3, 1e-2, b_a + e, b_w), pa_m(1e-3, 1e-2, b_a - e, b_w);
    ImuPreintegration pw_p(1e-3, 1e-2, b_a, b_w + e), pw_m(1e-3, 1e-2, b_a, b_w - e);
    for (auto* p : {&pa_p, &pa_m, &pw_p, &pw_m})
      ASSERT_TRUE(PreintegrateBetween(imu, 0.011, 0.25, p));
    const Eigen::Vector3d dv_dba = (pa_p.dv() - pa_m.dv()) / (2 * h);
    const Eigen::Vector3d dp_dba = (pa_p.dp() - pa_m.dp()) / (2 * h);
    const Eigen::Vector3d dv_dbw = (pw_p.dv() - pw_m.dv()) / (2 * h);
    const Eigen::Vector3d dp_dbw = (pw_p.dp() - pw_m.dp()) / (2 * h);
    const Eigen::Vector3d dR_dbw = LogSo3(pw_m.dR().transpose() * pw_p.dR()) / (2 * h);
    // Central differences of smooth functions: good to ~1e-8 here.
    EXPECT_LT((dv_dba - pre.J_dv_dba().col(k)).norm(), 1e-6) << k;
    EXPECT_LT((dp_dba - pre.J_dp_dba().col(k)).norm(), 1e-6) << k;
    EXPECT_LT((dv_dbw - pre.J_dv_dbw().col(k)).norm(), 1e-6) << k;
    EXPECT_LT((dp_dbw - pre.J_dp_dbw().col(k)).norm(), 1e-6) << k;
    EXPECT_LT((dR_dbw - pre.J_dR_dbw().col(k)).norm(), 1e-6) << k;
  }
}

TEST(ImuPreintegration, CovarianceMatchesMonteCarlo) {
  const std::vector<ImuSample> clean = SmoothSamples(0.0, 0.1);
  const double sg = 8.7e-4, sa = 2e-2, rate = 500.0;
  ImuPreintegration nominal(sg, sa, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  ASSERT_TRUE(PreintegrateBetween(clean, 0.0, 0.1, &nominal));
  // Noise on the step means: the discrete white noise of the model, sigma / sqrt(dt).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const int runs = 4000;
  Matrix9d C = Matrix9d::Zero();
  for (int r = 0; r < runs; ++r) {
    ImuPreintegration p(sg, sa, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    for (size_t k = 0; k + 1 < clean.size(); ++k) {
      const double dt = clean[k + 1].t_s - clean[k].t_s;
      Eigen::Vector3d w = 0.5 * (clean[k].U_w + clean[k + 1].U_w);
      Eigen::Vector3d a = 0.5 * (clean[k].U_a + clean[k + 1].U_a);
      for (int i = 0; i < 3; ++i) {
        w[i] += sg * std::sqrt(rate) * n(rng);
        a[i] += sa * std::sqrt(rate) * n(rng);
      }
      p.Integrate(w, a, dt);
    }
    Eigen::Matrix<double, 9, 1> e;
    e << LogSo3(nominal.dR().transpose() * p.dR()), p.dv() - nominal.dv(), p.dp() - nominal.dp();
    C += e * e.transpose() / runs;
  }
  // 4000 runs estimate a variance to about 2.2 % (1 sigma): 10 % is a 4.5-sigma band.
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(C(i, i) / nominal.covariance()(i, i), 1.0, 0.10) << "component " << i;
  }
}

TEST(ImuPreintegration, RefusesAnIntervalTheSamplesDoNotCover) {
  const std::vector<ImuSample> imu = SmoothSamples(0.0, 0.1);
  ImuPreintegration pre(1e-3, 1e-2, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_FALSE(PreintegrateBetween(imu, 0.05, 0.2, &pre));
  EXPECT_FALSE(PreintegrateBetween(imu, -0.01, 0.05, &pre));
  EXPECT_FALSE(PreintegrateBetween(imu, 0.05, 0.05, &pre));
  EXPECT_FALSE(PreintegrateBetween({}, 0.0, 0.05, &pre));
  EXPECT_EQ(pre.dt_s(), 0.0);
}

}  // namespace
}  // namespace mocomp::calib
