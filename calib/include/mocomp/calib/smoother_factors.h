#ifndef MOCOMP_CALIB_SMOOTHER_FACTORS_H_
#define MOCOMP_CALIB_SMOOTHER_FACTORS_H_

#include <ceres/ceres.h>
#include <Eigen/Core>

#include "mocomp/calib/imu_preintegration.h"
#include "mocomp/core/ots_imu_ekf.h"

namespace mocomp::calib {

// The parameter blocks of one smoother state (the EKF's state, paper eq. 13):
//   pose [W_p_U (3), W_q_U (4, Eigen's x y z w)]   tangent [dp, dtheta], dtheta on the right
//   velocity W_v_U (3), biases [U_b_a (3), U_b_w (3)].
// BoxPlus of the EKF and PoseManifold::Plus are the same operation, so that covariances of
// the smoother and the filter are expressed in the same error coordinates.
struct SmootherStateBlocks {
  double pose[7] = {0, 0, 0, 0, 0, 0, 1};
  double velocity[3] = {0, 0, 0};
  double bias[6] = {0, 0, 0, 0, 0, 0};

  void Set(const EkfState& x);
  EkfState Get() const;
};

// The pose manifold: x [+] d = (p + dp, q Exp(dtheta)), the rotation a QuaternionManifold.
class PoseManifold : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

// One marker of the target seen in W: r = L (W_p_U + W_R_U U_p - W_z) with L^T L the inverse
// of the marker's covariance. Parameter: the pose block. 3 residuals.
ceres::CostFunction* MakeMarkerFactor(const Eigen::Vector3d& U_p, const Eigen::Vector3d& W_z,
                                      const Eigen::Matrix3d& covariance_m2);

// The preintegrated IMU between states i and j (Forster et al. 2017, eq. 45), whitened by the
// preintegration covariance:
//   r_R = Log((dR Exp(J_dR_dbw db_w))^T R_i^T R_j)
//   r_v = R_i^T (v_j - v_i - W_g T) - (dv + J_dv_dba db_a + J_dv_dbw db_w)
//   r_p = R_i^T (p_j - p_i - v_i T - W_g T^2 / 2) - (dp + J_dp_dba db_a + J_dp_dbw db_w)
// with db = b_i - b_lin. Parameters: pose_i, velocity_i, bias_i, pose_j, velocity_j.
// 9 residuals. The factor keeps a copy of `pre`. Its Jacobians (and the marker's and the bias
// walk's) are analytic: the smoother spends most of its evaluation in these factors.
ceres::CostFunction* MakeImuFactor(const ImuPreintegration& pre, const Eigen::Vector3d& W_g);

// MakeImuFactor with gravity W_g (m/s^2, in W) as a sixth parameter block (3), for the target
// calibration.
ceres::CostFunction* MakeImuGravityFactor(const ImuPreintegration& pre);

// A marker whose position U_p in U is unknown: r = L (W_p_U + W_R_U U_p - W_z). Parameters: the
// pose block and U_p (3).
ceres::CostFunction* MakeFreeMarkerFactor(const Eigen::Vector3d& W_z,
                                          const Eigen::Matrix3d& covariance_m2);

// The biases' random walk over dt: r = (b_j - b_i) / (sigma_walk sqrt(dt)), accelerometer and
// gyro. Parameters: bias_i, bias_j. 6 residuals.
ceres::CostFunction* MakeBiasWalkFactor(double accel_bias_walk, double gyro_bias_walk, double dt_s);

// A Gaussian prior on one state in its tangent space at the linearisation point x_lin:
//   r = A (x [-] x_lin) + c,   x [-] x_lin = [p - p_lin, Log(R_lin^T R), v - v_lin, b - b_lin],
// which is what marginalising states out of a window leaves behind (A^T A = H, A^T c = g of the
// Schur complement). Parameters: pose, velocity, bias. 15 residuals.
ceres::CostFunction* MakeStatePrior(const Eigen::Matrix<double, 15, 15>& A,
                                    const Eigen::Matrix<double, 15, 1>& c, const EkfState& x_lin);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_SMOOTHER_FACTORS_H_
