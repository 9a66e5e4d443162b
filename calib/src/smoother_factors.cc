#include "mocomp/calib/smoother_factors.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "mocomp/calib/quaternion_manifold.h"
#include "mocomp/core/quaternion_exp.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// W with W^T W = covariance^-1 (the whitening of a residual).
template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(const Eigen::Matrix<double, N, N>& covariance) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(0.5 * (covariance + covariance.transpose()));
  return llt.matrixL().solve(Eigen::Matrix<double, N, N>::Identity());
}

struct ImuResidual {
  Eigen::Quaterniond q_dR;
  Eigen::Vector3d dv, dp, b_a_lin, b_w_lin, W_g;
  Eigen::Matrix3d J_dR_dbw, J_dv_dba, J_dv_dbw, J_dp_dba, J_dp_dbw;
  double T_s;
  Matrix9d W;

  // The residual with gravity W_g_T as a parameter (for autodiff in the target calibration;
  // ImuFactor below is the same residual with its Jacobians by hand).
  template <typename T>
  void Residual(const T* pose_i, const T* v_i_, const T* b_i, const T* pose_j, const T* v_j_,
                const Vec3<T>& W_g_T, T* residual) const {
    const Eigen::Map<const Vec3<T>> p_i(pose_i), p_j(pose_j), v_i(v_i_), v_j(v_j_);
    const Eigen::Map<const Eigen::Quaternion<T>> q_i(pose_i + 3), q_j(pose_j + 3);
    const Vec3<T> dba = Eigen::Map<const Vec3<T>>(b_i) - b_a_lin.cast<T>();
    const Vec3<T> dbw = Eigen::Map<const Vec3<T>>(b_i + 3) - b_w_lin.cast<T>();
    const Eigen::Quaternion<T> q_corr = q_dR.cast<T>() * QuatExp<T>(J_dR_dbw.cast<T>() * dbw);
    const Eigen::Quaternion<T> q_i_inv = q_i.conjugate();
    const T t(T_s);
    Eigen::Matrix<T, 9, 1> r;
    r.template head<3>() = QuatLog<T>(q_corr.conjugate() * (q_i_inv * q_j));
    r.template segment<3>(3) = q_i_inv * (v_j - v_i - W_g_T * t) -
                               (dv.cast<T>() + J_dv_dba.cast<T>() * dba + J_dv_dbw.cast<T>() * dbw);
    r.template tail<3>() = q_i_inv * (p_j - p_i - v_i * t - T(0.5) * W_g_T * t * t) -
                           (dp.cast<T>() + J_dp_dba.cast<T>() * dba + J_dp_dbw.cast<T>() * dbw);
    Eigen::Map<Eigen::Matrix<T, 9, 1>> out(residual);
    out = W.cast<T>() * r;
  }
};

// The same with gravity as a parameter (for the target calibration).
struct ImuGravityResidual {
  ImuResidual imu;
  template <typename T>
  bool operator()(const T* pose_i, const T* v_i, const T* b_i, const T* pose_j, const T* v_j,
                  const T* W_g, T* residual) const {
    imu.Residual<T>(pose_i, v_i, b_i, pose_j, v_j, Eigen::Map<const Vec3<T>>(W_g), residual);
    return true;
  }
};

// A marker whose position in U is a parameter.
struct FreeMarkerResidual {
  Eigen::Vector3d W_z;
  Eigen::Matrix3d W;

  template <typename T>
  bool operator()(const T* pose, const T* U_p, T* residual) const {
    const Eigen::Map<const Vec3<T>> p(pose), m(U_p);
    const Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    Eigen::Map<Vec3<T>> out(residual);
    out = W.cast<T>() * (p + q * m - W_z.cast<T>());
    return true;
  }
};

struct StatePriorResidual {
  Eigen::Matrix<double, 15, 15> A;
  Eigen::Matrix<double, 15, 1> c;
  Eigen::Vector3d p_lin, v_lin;
  Eigen::Quaterniond q_lin;
  Eigen::Matrix<double, 6, 1> b_lin;

  template <typename T>
  bool operator()(const T* pose, const T* v, const T* b, T* residual) const {
    Eigen::Matrix<T, 15, 1> d;
    d.template head<3>() = Eigen::Map<const Vec3<T>>(pose) - p_lin.cast<T>();
    d.template segment<3>(3) =
        QuatLog<T>(q_lin.conjugate().cast<T>() * Eigen::Map<const Eigen::Quaternion<T>>(pose + 3));
    d.template segment<3>(6) = Eigen::Map<const Vec3<T>>(v) - v_lin.cast<T>();
    d.template tail<6>() = Eigen::Map<const Eigen::Matrix<T, 6, 1>>(b) - b_lin.cast<T>();
    Eigen::Map<Eigen::Matrix<T, 15, 1>> out(residual);
    out = A.cast<T>() * d + c.cast<T>();
    return true;
  }
};

// Writes a Jacobian with respect to a pose's tangent [dp, dtheta] as the Jacobian with respect
// to its ambient [p, q] that Ceres asks for: J_ambient = J_tangent * MinusJacobian, so that
// J_ambient * PlusJacobian = J_tangent (MinusJacobian is PlusJacobian's left inverse).
template <int R>
void TangentToAmbient(const double* pose, const Eigen::Matrix<double, R, 6>& J_tangent,
                      double* J_ambient) {
  Eigen::Matrix<double, 6, 7, Eigen::RowMajor> M;
  PoseManifold().MinusJacobian(pose, M.data());
  Eigen::Map<Eigen::Matrix<double, R, 7, Eigen::RowMajor>> J(J_ambient);
  J = J_tangent * M;
}

// The marker factor with its Jacobians by hand (it is most of the residual blocks):
//   J_r_dp = W,  J_r_dtheta = -W R [U_p]x   (R Exp(dtheta) U_p = R U_p - R [U_p]x dtheta).
class MarkerFactor : public ceres::SizedCostFunction<3, 7> {
 public:
  MarkerFactor(const Eigen::Vector3d& U_p, const Eigen::Vector3d& W_z, const Eigen::Matrix3d& W)
      : U_p_(U_p), W_z_(W_z), W_(W) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* pose = parameters[0];
    const Eigen::Map<const Eigen::Vector3d> p(pose);
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Quaterniond>(pose + 3).toRotationMatrix();
    Eigen::Map<Eigen::Vector3d> out(residuals);
    out = W_ * (p + R * U_p_ - W_z_);
    if (jacobians && jacobians[0]) {
      Eigen::Matrix<double, 3, 6> J;
      J.leftCols<3>() = W_;
      J.rightCols<3>() = -W_ * R * Hat(U_p_);
      TangentToAmbient<3>(pose, J, jacobians[0]);
    }
    return true;
  }

 private:
  Eigen::Vector3d U_p_, W_z_;
  Eigen::Matrix3d W_;
};

// The preintegrated IMU factor with its Jacobians by hand (Forster et al. 2017, appendix),
// right perturbations R Exp(dtheta), with E = dR_corr^T R_i^T R_j and r_R = Log(E):
//   J_rR_dtheta_i = -Jr^-1(r_R) R_j^T R_i,   J_rR_dtheta_j = Jr^-1(r_R),
//   J_rR_dbw = -Jr^-1(r_R) E^T Jr(J_dR_dbw db_w) J_dR_dbw,
//   J_rv_dtheta_i = [R_i^T (v_j - v_i - W_g T)]x,  J_rv_dv_i = -R_i^T,  J_rv_dv_j = R_i^T,
//   J_rp_dtheta_i = [R_i^T (p_j - p_i - v_i T - W_g T^2/2)]x,  J_rp_dp_i = -R_i^T,
//   J_rp_dp_j = R_i^T,  J_rp_dv_i = -R_i^T T,  and the bias Jacobians of dv and dp negated.
// Autodiff through the quaternion Exp and Log cost most of a batch solve's evaluation.
class ImuFactor : public ceres::SizedCostFunction<9, 7, 3, 6, 7, 3> {
 public:
  explicit ImuFactor(const ImuResidual& r) : r_(r), dR_(r.q_dR.toRotationMatrix()) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* pose_i = parameters[0];
    const double* pose_j = parameters[3];
    const Eigen::Map<const Eigen::Vector3d> p_i(pose_i), p_j(pose_j), v_i(parameters[1]),
        v_j(parameters[4]), b_a(parameters[2]), b_w(parameters[2] + 3);
    const Eigen::Matrix3d R_i = Eigen::Map<const Eigen::Quaterniond>(pose_i + 3).toRotationMatrix();
    const Eigen::Matrix3d R_j = Eigen::Map<const Eigen::Quaterniond>(pose_j + 3).toRotationMatrix();
    const Eigen::Vector3d dba = b_a - r_.b_a_lin, dbw = b_w - r_.b_w_lin;
    const double T = r_.T_s;
    const Eigen::Vector3d phi_corr = r_.J_dR_dbw * dbw;
    const Eigen::Matrix3d dR_corr = dR_ * ExpSo3(phi_corr);
    const Eigen::Matrix3d E = dR_corr.transpose() * R_i.transpose() * R_j;
    const Eigen::Vector3d u = R_i.transpose() * (v_j - v_i - r_.W_g * T);
    const Eigen::Vector3d w = R_i.transpose() * (p_j - p_i - v_i * T - 0.5 * r_.W_g * T * T);
    Eigen::Matrix<double, 9, 1> r;
    r.head<3>() = LogSo3(E);
    r.segment<3>(3) = u - (r_.dv + r_.J_dv_dba * dba + r_.J_dv_dbw * dbw);
    r.tail<3>() = w - (r_.dp + r_.J_dp_dba * dba + r_.J_dp_dbw * dbw);
    Eigen::Map<Eigen::Matrix<double, 9, 1>> out(residuals);
    out = r_.W * r;
    if (!jacobians) return true;

    // W * J coefficient by coefficient: Eigen sends fixed products this size through its blocked
    // GEMM, 5 times slower here, and this factor is evaluated at every iteration of every step.
    const Eigen::Matrix3d Jr_inv = RightJacobianInverseSo3(r.head<3>());
    const Eigen::Matrix3d R_iT = R_i.transpose();
    if (jacobians[0]) {  // pose_i [dp, dtheta]
      Eigen::Matrix<double, 9, 6> J = Eigen::Matrix<double, 9, 6>::Zero();
      J.block<3, 3>(0, 3) = -Jr_inv * R_j.transpose() * R_i;
      J.block<3, 3>(3, 3) = Hat(u);
      J.block<3, 3>(6, 0) = -R_iT;
      J.block<3, 3>(6, 3) = Hat(w);
      TangentToAmbient<9>(pose_i, r_.W.lazyProduct(J), jacobians[0]);
    }
    if (jacobians[1]) {  // v_i
      Eigen::Matrix<double, 9, 3> J = Eigen::Matrix<double, 9, 3>::Zero();
      J.block<3, 3>(3, 0) = -R_iT;
      J.block<3, 3>(6, 0) = -R_iT * T;
      Eigen::Map<Eigen::Matrix<double, 9, 3, Eigen::RowMajor>> J_out(jacobians[1]);
      J_out = r_.W.lazyProduct(J);
    }
    if (jacobians[2]) {  // [b_a, b_w] of i
      Eigen::Matrix<double, 9, 6> J = Eigen::Matrix<double, 9, 6>::Zero();
      J.block<3, 3>(0, 3) = -Jr_inv * E.transpose() * RightJacobianSo3(phi_corr) * r_.J_dR_dbw;
      J.block<3, 3>(3, 0) = -r_.J_dv_dba;
      J.block<3, 3>(3, 3) = -r_.J_dv_dbw;
      J.block<3, 3>(6, 0) = -r_.J_dp_dba;
      J.block<3, 3>(6, 3) = -r_.J_dp_dbw;
      Eigen::Map<Eigen::Matrix<double, 9, 6, Eigen::RowMajor>> J_out(jacobians[2]);
      J_out = r_.W.lazyProduct(J);
    }
    if (jacobians[3]) {  // pose_j
      Eigen::Matrix<double, 9, 6> J = Eigen::Matrix<double, 9, 6>::Zero();
      J.block<3, 3>(0, 3) = Jr_inv;
      J.block<3, 3>(6, 0) = R_iT;
      TangentToAmbient<9>(pose_j, r_.W.lazyProduct(J), jacobians[3]);
    }
    if (jacobians[4]) {  // v_j
      Eigen::Matrix<double, 9, 3> J = Eigen::Matrix<double, 9, 3>::Zero();
      J.block<3, 3>(3, 0) = R_iT;
      Eigen::Map<Eigen::Matrix<double, 9, 3, Eigen::RowMajor>> J_out(jacobians[4]);
      J_out = r_.W.lazyProduct(J);
    }
    return true;
  }

 private:
  ImuResidual r_;
  Eigen::Matrix3d dR_;
};

// The biases' random walk: r = diag(inv_sigma) (b_j - b_i).
class BiasWalkFactor : public ceres::SizedCostFunction<6, 6, 6> {
 public:
  explicit BiasWalkFactor(const Eigen::Matrix<double, 6, 1>& inv_sigma) : inv_sigma_(inv_sigma) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    using Vector6 = Eigen::Matrix<double, 6, 1>;
    using Matrix6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
    Eigen::Map<Vector6> out(residuals);
    out = inv_sigma_.cwiseProduct(Eigen::Map<const Vector6>(parameters[1]) -
                                  Eigen::Map<const Vector6>(parameters[0]));
    for (int k = 0; jacobians && k < 2; ++k) {
      if (!jacobians[k]) continue;
      Eigen::Map<Matrix6> J_out(jacobians[k]);
      J_out = (k == 0 ? -1.0 : 1.0) * Matrix6(inv_sigma_.asDiagonal());
    }
    return true;
  }

 private:
  Eigen::Matrix<double, 6, 1> inv_sigma_;
};

}  // namespace

void SmootherStateBlocks::Set(const EkfState& x) {
  Eigen::Map<Eigen::Vector3d>{pose} = x.W_p_U;
  Eigen::Map<Eigen::Quaterniond>{pose + 3} = x.W_q_U.normalized();
  Eigen::Map<Eigen::Vector3d>{velocity} = x.W_v_U;
  Eigen::Map<Eigen::Vector3d>{bias} = x.U_b_a;
  Eigen::Map<Eigen::Vector3d>{bias + 3} = x.U_b_w;
}

EkfState SmootherStateBlocks::Get() const {
  EkfState x;
  x.W_p_U = Eigen::Map<const Eigen::Vector3d>(pose);
  x.W_q_U = Eigen::Map<const Eigen::Quaterniond>(pose + 3).normalized();
  x.W_v_U = Eigen::Map<const Eigen::Vector3d>(velocity);
  x.U_b_a = Eigen::Map<const Eigen::Vector3d>(bias);
  x.U_b_w = Eigen::Map<const Eigen::Vector3d>(bias + 3);
  return x;
}

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  for (int k = 0; k < 3; ++k) x_plus_delta[k] = x[k] + delta[k];
  return QuaternionManifold().Plus(x + 3, delta + 3, x_plus_delta + 3);
}

bool PoseManifold::PlusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> J(jacobian);
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> J_q_dtheta;
  QuaternionManifold().PlusJacobian(x + 3, J_q_dtheta.data());
  J.setZero();
  J.topLeftCorner<3, 3>().setIdentity();
  J.bottomRightCorner<4, 3>() = J_q_dtheta;
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  for (int k = 0; k < 3; ++k) y_minus_x[k] = y[k] - x[k];
  return QuaternionManifold().Minus(y + 3, x + 3, y_minus_x + 3);
}

bool PoseManifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobian);
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> J_dtheta_q;
  QuaternionManifold().MinusJacobian(x + 3, J_dtheta_q.data());
  J.setZero();
  J.topLeftCorner<3, 3>().setIdentity();
  J.bottomRightCorner<3, 4>() = J_dtheta_q;
  return true;
}

ceres::CostFunction* MakeMarkerFactor(const Eigen::Vector3d& U_p, const Eigen::Vector3d& W_z,
                                      const Eigen::Matrix3d& covariance_m2) {
  return new MarkerFactor(U_p, W_z, SqrtInformation<3>(covariance_m2));
}

namespace {

void FillImuResidual(const ImuPreintegration& pre, const Eigen::Vector3d& W_g, ImuResidual* r) {
  r->q_dR = Eigen::Quaterniond(pre.dR()).normalized();
  r->dv = pre.dv();
  r->dp = pre.dp();
  r->b_a_lin = pre.U_b_a_lin();
  r->b_w_lin = pre.U_b_w_lin();
  r->W_g = W_g;
  r->J_dR_dbw = pre.J_dR_dbw();
  r->J_dv_dba = pre.J_dv_dba();
  r->J_dv_dbw = pre.J_dv_dbw();
  r->J_dp_dba = pre.J_dp_dba();
  r->J_dp_dbw = pre.J_dp_dbw();
  r->T_s = pre.dt_s();
  r->W = SqrtInformation<9>(pre.covariance());
}

}  // namespace

ceres::CostFunction* MakeImuFactor(const ImuPreintegration& pre, const Eigen::Vector3d& W_g) {
  ImuResidual r;
  FillImuResidual(pre, W_g, &r);
  return new ImuFactor(r);
}

ceres::CostFunction* MakeImuGravityFactor(const ImuPreintegration& pre) {
  auto* r = new ImuGravityResidual;
  FillImuResidual(pre, Eigen::Vector3d::Zero(), &r->imu);
  return new ceres::AutoDiffCostFunction<ImuGravityResidual, 9, 7, 3, 6, 7, 3, 3>(r);
}

ceres::CostFunction* MakeFreeMarkerFactor(const Eigen::Vector3d& W_z,
                                          const Eigen::Matrix3d& covariance_m2) {
  return new ceres::AutoDiffCostFunction<FreeMarkerResidual, 3, 7, 3>(
      new FreeMarkerResidual{W_z, SqrtInformation<3>(covariance_m2)});
}

ceres::CostFunction* MakeBiasWalkFactor(double accel_bias_walk, double gyro_bias_walk,
                                        double dt_s) {
  const double s = std::sqrt(std::max(dt_s, 1e-9));
  Eigen::Matrix<double, 6, 1> inv_sigma;
  inv_sigma.head<3>().setConstant(1.0 / (accel_bias_walk * s));
  inv_sigma.tail<3>().setConstant(1.0 / (gyro_bias_walk * s));
  return new BiasWalkFactor(inv_sigma);
}

ceres::CostFunction* MakeStatePrior(const Eigen::Matrix<double, 15, 15>& A,
                                    const Eigen::Matrix<double, 15, 1>& c, const EkfState& x_lin) {
  auto* r = new StatePriorResidual;
  r->A = A;
  r->c = c;
  r->p_lin = x_lin.W_p_U;
  r->q_lin = x_lin.W_q_U.normalized();
  r->v_lin = x_lin.W_v_U;
  r->b_lin << x_lin.U_b_a, x_lin.U_b_w;
  return new ceres::AutoDiffCostFunction<StatePriorResidual, 15, 7, 3, 6>(r);
}

}  // namespace mocomp::calib
