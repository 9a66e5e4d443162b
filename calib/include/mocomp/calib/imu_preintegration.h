#ifndef MOCOMP_CALIB_IMU_PREINTEGRATION_H_
#define MOCOMP_CALIB_IMU_PREINTEGRATION_H_

#include <vector>

#include <Eigen/Core>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp::calib {

using Matrix9d = Eigen::Matrix<double, 9, 9>;

// IMU preintegration on the manifold (Forster et al., "On-Manifold Preintegration for Real-Time
// Visual-Inertial Odometry", 2017): the IMU samples between two states i and j summarised as a
// relative motion in the frame U_i that does not depend on the states,
//
//   dR = prod Exp((w_k - b_w) dt_k),  dv = sum dR_k (a_k - b_a) dt_k,
//   dp = sum dv_k dt_k + 1/2 dR_k (a_k - b_a) dt_k^2,
//
// so that R_j = R_i dR, v_j = v_i + W_g T + R_i dv, p_j = p_i + v_i T + 1/2 W_g T^2 + R_i dp.
// The specific force acts at the mid-step attitude, as in the EKF's PropagateNominal, so both
// integrate the same samples to the same motion. The biases are fixed at the linearisation
// point b_lin; a later change db is applied to first order through the bias Jacobians
// (dR Exp(J_dR_dbw db_w), dv + J_dv_dba db_a + J_dv_dbw db_w, likewise dp).
class ImuPreintegration {
 public:
  // The continuous white-noise densities (rad/s/sqrt(Hz), m/s^2/sqrt(Hz)) and the biases at which
  // the samples are integrated.
  ImuPreintegration(double gyro_noise_density, double accel_noise_density,
                    const Eigen::Vector3d& U_b_a_lin, const Eigen::Vector3d& U_b_w_lin);

  // Integrates one step of dt seconds with the mean angular rate and specific force over it.
  void Integrate(const Eigen::Vector3d& U_w, const Eigen::Vector3d& U_a, double dt);

  double dt_s() const { return T_; }
  const Eigen::Matrix3d& dR() const { return dR_; }
  const Eigen::Vector3d& dv() const { return dv_; }
  const Eigen::Vector3d& dp() const { return dp_; }
  // Covariance of the preintegration error [dtheta, dv, dp] (right perturbation of dR).
  const Matrix9d& covariance() const { return cov_; }
  const Eigen::Matrix3d& J_dR_dbw() const { return J_dR_dbw_; }
  const Eigen::Matrix3d& J_dv_dba() const { return J_dv_dba_; }
  const Eigen::Matrix3d& J_dv_dbw() const { return J_dv_dbw_; }
  const Eigen::Matrix3d& J_dp_dba() const { return J_dp_dba_; }
  const Eigen::Matrix3d& J_dp_dbw() const { return J_dp_dbw_; }
  const Eigen::Vector3d& U_b_a_lin() const { return b_a_; }
  const Eigen::Vector3d& U_b_w_lin() const { return b_w_; }

  // The state at j predicted from the state at i (the biases of x_i are used to first order;
  // x_i's biases are carried over).
  EkfState Predict(const EkfState& x_i, const Eigen::Vector3d& W_g) const;

 private:
  double qg_, qa_;
  Eigen::Vector3d b_a_, b_w_;
  double T_ = 0.0;
  Eigen::Matrix3d dR_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dv_ = Eigen::Vector3d::Zero(), dp_ = Eigen::Vector3d::Zero();
  Matrix9d cov_ = Matrix9d::Zero();
  Eigen::Matrix3d J_dR_dbw_ = Eigen::Matrix3d::Zero(), J_dv_dba_ = Eigen::Matrix3d::Zero(),
                  J_dv_dbw_ = Eigen::Matrix3d::Zero(), J_dp_dba_ = Eigen::Matrix3d::Zero(),
                  J_dp_dbw_ = Eigen::Matrix3d::Zero();
};

// Preintegrates the samples of `imu` (sorted by time) between t0_s and t1_s; the inputs are
// interpolated linearly at both ends and averaged over each step (trapezoidal), as the EKF does.
// Requires imu to cover [t0_s, t1_s]; returns false otherwise (nothing integrated).
bool PreintegrateBetween(const std::vector<ImuSample>& imu, double t0_s, double t1_s,
                         ImuPreintegration* pre);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_IMU_PREINTEGRATION_H_
