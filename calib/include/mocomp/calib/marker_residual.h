#ifndef MOCOMP_CALIB_MARKER_RESIDUAL_H_
#define MOCOMP_CALIB_MARKER_RESIDUAL_H_

#include <ceres/ceres.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocomp/core/frames.h"

namespace mocomp::calib {

// Whitened residual of one marker: S * (W_p_meas - W_T_B * B_T_H * H_T_M * M_p), with S^T S the
// inverse of the marker's covariance. Parameters: W_q_B (x, y, z, w), W_p_B, H_q_M, H_p_M.
struct MarkerResidual {
  MarkerResidual(const Pose& B_T_H, const Eigen::Vector3d& M_p, const Eigen::Vector3d& W_p,
                 const Eigen::Matrix3d& S)
      : B_T_H_(B_T_H), M_p_(M_p), W_p_(W_p), S_(S) {}

  template <typename T>
  bool operator()(const T* W_q_B, const T* W_p_B, const T* H_q_M, const T* H_p_M, T* r) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_WB(W_q_B), q_HM(H_q_M);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_WB(W_p_B), p_HM(H_p_M);
    const Eigen::Matrix<T, 3, 1> H_p = q_HM * M_p_.cast<T>() + p_HM;
    const Eigen::Matrix<T, 3, 1> B_p = B_T_H_.linear().cast<T>() * H_p + B_T_H_.translation().cast<T>();
    const Eigen::Matrix<T, 3, 1> W_p = q_WB * B_p + p_WB;
    Eigen::Map<Eigen::Matrix<T, 3, 1>> res(r);
    res = S_.cast<T>() * (W_p_.cast<T>() - W_p);
    return true;
  }

  static ceres::CostFunction* Create(const Pose& B_T_H, const Eigen::Vector3d& M_p,
                                     const Eigen::Vector3d& W_p, const Eigen::Matrix3d& S) {
    return new ceres::AutoDiffCostFunction<MarkerResidual, 3, 4, 3, 4, 3>(
        new MarkerResidual(B_T_H, M_p, W_p, S));
  }

  Pose B_T_H_;
  Eigen::Vector3d M_p_, W_p_;
  Eigen::Matrix3d S_;
};

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_MARKER_RESIDUAL_H_
