#include "mocomp/calib/imu_preintegration.h"

#include <algorithm>

#include "mocomp/core/se3.h"

namespace mocomp::calib {

ImuPreintegration::ImuPreintegration(double gyro_noise_density, double accel_noise_density,
                                     const Eigen::Vector3d& U_b_a_lin,
                                     const Eigen::Vector3d& U_b_w_lin)
    : qg_(gyro_noise_density * gyro_noise_density),
      qa_(accel_noise_density * accel_noise_density),
      b_a_(U_b_a_lin),
      b_w_(U_b_w_lin) {}

void ImuPreintegration::Integrate(const Eigen::Vector3d& U_w, const Eigen::Vector3d& U_a,
                                  double dt) {
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d w = U_w - b_w_, a = U_a - b_a_;
  const Eigen::Vector3d phi = w * dt;
  const Eigen::Matrix3d E_half = ExpSo3(0.5 * phi);
  const Eigen::Matrix3d dR_mid = dR_ * E_half;
  const Eigen::Matrix3d Rmid_a = dR_mid * Hat(a);
  const Eigen::Matrix3d E_half_inv = E_half.transpose();
  // The mid-step attitude's dependence on the gyro bias (right perturbation).
  const Eigen::Matrix3d J_Rmid_dbw =
      E_half_inv * J_dR_dbw_ - RightJacobianSo3(0.5 * phi) * (0.5 * dt);

  // Error propagation, [dtheta, dv, dp]: the old values on the right.
  Matrix9d A = Matrix9d::Identity();
  A.block<3, 3>(0, 0) = ExpSo3(-phi);
  A.block<3, 3>(3, 0) = -Rmid_a * E_half_inv * dt;
  A.block<3, 3>(6, 0) = 0.5 * A.block<3, 3>(3, 0) * dt;
  A.block<3, 3>(6, 3) = Eigen::Matrix3d::Identity() * dt;
  Eigen::Matrix<double, 9, 6> B = Eigen::Matrix<double, 9, 6>::Zero();
  B.block<3, 3>(0, 0) = RightJacobianSo3(phi) * dt;
  B.block<3, 3>(3, 3) = dR_mid * dt;
  B.block<3, 3>(6, 3) = 0.5 * dR_mid * dt * dt;
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  Q.topLeftCorner<3, 3>().diagonal().setConstant(qg_ / dt);
  Q.bottomRightCorner<3, 3>().diagonal().setConstant(qa_ / dt);
  cov_ = A * cov_ * A.transpose() + B * Q * B.transpose();

  // Bias Jacobians (p before v before R: each uses the others' old values).
  J_dp_dba_ += J_dv_dba_ * dt - 0.5 * dR_mid * dt * dt;
  J_dp_dbw_ += J_dv_dbw_ * dt - 0.5 * Rmid_a * J_Rmid_dbw * dt * dt;
  J_dv_dba_ -= dR_mid * dt;
  J_dv_dbw_ -= Rmid_a * J_Rmid_dbw * dt;
  J_dR_dbw_ = ExpSo3(-phi) * J_dR_dbw_ - RightJacobianSo3(phi) * dt;

  dp_ += dv_ * dt + 0.5 * dR_mid * a * dt * dt;
  dv_ += dR_mid * a * dt;
  dR_ = dR_ * ExpSo3(phi);
  T_ += dt;
}

EkfState ImuPreintegration::Predict(const EkfState& x_i, const Eigen::Vector3d& W_g) const {
  const Eigen::Vector3d dba = x_i.U_b_a - b_a_, dbw = x_i.U_b_w - b_w_;
  const Eigen::Matrix3d R_i = x_i.W_q_U.toRotationMatrix();
  EkfState x_j = x_i;
  x_j.W_q_U = Eigen::Quaterniond(R_i * dR_ * ExpSo3(J_dR_dbw_ * dbw)).normalized();
  x_j.W_v_U = x_i.W_v_U + W_g * T_ + R_i * (dv_ + J_dv_dba_ * dba + J_dv_dbw_ * dbw);
  x_j.W_p_U = x_i.W_p_U + x_i.W_v_U * T_ + 0.5 * W_g * T_ * T_ +
              R_i * (dp_ + J_dp_dba_ * dba + J_dp_dbw_ * dbw);
  return x_j;
}

namespace {

// The inputs at t (linear between the samples around it); imu[k].t_s <= t <= imu[k+1].t_s.
void InputsAt(const std::vector<ImuSample>& imu, size_t k, double t, Eigen::Vector3d* w,
              Eigen::Vector3d* a) {
  if (k + 1 >= imu.size() || imu[k + 1].t_s <= imu[k].t_s) {
    *w = imu[k].U_w;
    *a = imu[k].U_a;
    return;
  }
  const double s = (t - imu[k].t_s) / (imu[k + 1].t_s - imu[k].t_s);
  *w = imu[k].U_w + s * (imu[k + 1].U_w - imu[k].U_w);
  *a = imu[k].U_a + s * (imu[k + 1].U_a - imu[k].U_a);
}

}  // namespace

bool PreintegrateBetween(const std::vector<ImuSample>& imu, double t0_s, double t1_s,
                         ImuPreintegration* pre) {
  if (imu.empty() || !(t1_s > t0_s) || imu.front().t_s > t0_s || imu.back().t_s < t1_s) {
    return false;
  }
  auto after = [](const ImuSample& s, double t) { return s.t_s <= t; };
  // k: the last sample at or before t0.
  size_t k =
      static_cast<size_t>(std::lower_bound(imu.begin(), imu.end(), t0_s, after) - imu.begin()) - 1;
  double t = t0_s;
  Eigen::Vector3d w, a;
  InputsAt(imu, k, t, &w, &a);
  while (t < t1_s) {
    double t_next;
    Eigen::Vector3d w_next, a_next;
    if (k + 1 < imu.size() && imu[k + 1].t_s < t1_s) {
      ++k;
      t_next = imu[k].t_s;
      w_next = imu[k].U_w;
      a_next = imu[k].U_a;
    } else {
      t_next = t1_s;
      InputsAt(imu, k, t1_s, &w_next, &a_next);
    }
    pre->Integrate(0.5 * (w + w_next), 0.5 * (a + a_next), t_next - t);
    t = t_next;
    w = w_next;
    a = a_next;
  }
  return true;
}

}  // namespace mocomp::calib
