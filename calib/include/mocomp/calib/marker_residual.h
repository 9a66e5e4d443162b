#ifndef MOCOMP_CALIB_MARKER_RESIDUAL_H_
#define MOCOMP_CALIB_MARKER_RESIDUAL_H_

#include <ceres/ceres.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <utility>
#include <vector>

#include <ceres/dynamic_autodiff_cost_function.h>

#include "mocomp/core/frames.h"
#include "mocomp/core/serial_chain.h"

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
    const Eigen::Matrix<T, 3, 1> B_p =
        B_T_H_.linear().cast<T>() * H_p + B_T_H_.translation().cast<T>();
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

// The standard DH transform Rz(theta) Tz(d) Tx(a) Rx(alpha), for Jets too.
template <typename T>
Eigen::Matrix<T, 4, 4> DhMatrix(const T& a, const T& alpha, const T& d, const T& theta) {
  using std::cos;
  using std::sin;
  const T ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  Eigen::Matrix<T, 4, 4> M;
  M << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      T(0), sa, ca, d,                 //
      T(0), T(0), T(0), T(1);
  return M;
}

// The marker residual of MarkerResidual with the arm's kinematics as unknowns too (the
// distributed error model): B_T_H = prod_i DH(a_i + da_i, alpha_i + dalpha_i, d_i + dd_i,
// q_i + theta_i + dtheta_i). Parameters: W_q_B, W_p_B, H_q_M, H_p_M and the corrections
// [da, dalpha, dd, dtheta] of every joint (4 n, m and rad).
struct KinematicMarkerResidual {
  KinematicMarkerResidual(std::vector<DhJoint> chain, const JointVector& q,
                          const Eigen::Vector3d& M_p, const Eigen::Vector3d& W_p,
                          const Eigen::Matrix3d& S)
      : chain_(std::move(chain)), q_(q), M_p_(M_p), W_p_(W_p), S_(S) {}

  template <typename T>
  bool operator()(T const* const* x, T* r) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_WB(x[0]), q_HM(x[2]);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_WB(x[1]), p_HM(x[3]);
    const T* dh = x[4];
    Eigen::Matrix<T, 4, 4> B_T_H = Eigen::Matrix<T, 4, 4>::Identity();
    for (size_t i = 0; i < chain_.size(); ++i) {
      const DhJoint& j = chain_[i];
      B_T_H = B_T_H *
              DhMatrix<T>(T(j.a_m) + dh[4 * i], T(j.alpha_rad) + dh[4 * i + 1],
                          T(j.d_m) + dh[4 * i + 2],
                          T(q_[static_cast<Eigen::Index>(i)] + j.theta_offset_rad) + dh[4 * i + 3]);
    }
    const Eigen::Matrix<T, 3, 1> H_p = q_HM * M_p_.cast<T>() + p_HM;
    const Eigen::Matrix<T, 3, 1> B_p =
        B_T_H.template topLeftCorner<3, 3>() * H_p + B_T_H.template topRightCorner<3, 1>();
    const Eigen::Matrix<T, 3, 1> W_p = q_WB * B_p + p_WB;
    Eigen::Map<Eigen::Matrix<T, 3, 1>> res(r);
    res = S_.cast<T>() * (W_p_.cast<T>() - W_p);
    return true;
  }

  static ceres::CostFunction* Create(const std::vector<DhJoint>& chain, const JointVector& q,
                                     const Eigen::Vector3d& M_p, const Eigen::Vector3d& W_p,
                                     const Eigen::Matrix3d& S) {
    auto* f = new ceres::DynamicAutoDiffCostFunction<KinematicMarkerResidual, 8>(
        new KinematicMarkerResidual(chain, q, M_p, W_p, S));
    for (int size : {4, 3, 4, 3}) f->AddParameterBlock(size);
    f->AddParameterBlock(4 * static_cast<int>(chain.size()));
    f->SetNumResiduals(3);
    return f;
  }

  std::vector<DhJoint> chain_;
  JointVector q_;
  Eigen::Vector3d M_p_, W_p_;
  Eigen::Matrix3d S_;
};

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_MARKER_RESIDUAL_H_
