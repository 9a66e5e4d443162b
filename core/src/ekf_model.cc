#include "mocomp/core/ekf_model.h"

#include <type_traits>

#include "mocomp/core/quaternion_exp.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

using ekf::kA, ekf::kBa, ekf::kBw, ekf::kJ, ekf::kP, ekf::kTh, ekf::kV;

// The states of the integrator chain p, v, a, j (the first `order` of them are estimated when
// the acceleration is a state) and 1 / n!.
constexpr int kChain[4] = {kP, kV, kA, kJ};
constexpr double kInverseFactorial[8] = {1.0,      1.0,       1.0 / 2,   1.0 / 6,
                                         1.0 / 24, 1.0 / 120, 1.0 / 720, 1.0 / 5040};

// The non-identity blocks of the error-state transition of one IMU step. With the IMU as input
// the position and velocity depend on the attitude and the biases through the specific force;
// with the acceleration as a state they depend on the chain's higher derivatives alone.
struct Transition {
  // The position's blocks are the velocity's times dt / 2 (the specific force at the
  // mid-interval attitude, integrated once and twice), so they are not kept.
  Eigen::Matrix3d F_v_th, F_v_ba, F_v_bw, F_th_th, F_th_bw;
  double dt;
  int chain_order;
  int active_states;  // ActiveStates of the model
};

// Y = X F^T for the block structure of F, on the first N rows and columns (the active states,
// which F does not mix with the others): it reads only X's top-left N x N block and writes only
// Y's. X and Y must differ. F P F^T of a symmetric P is formed as (P F^T)^T F^T: two passes over
// column blocks, which are contiguous in Eigen's column-major storage (row blocks, of F X, are
// strided). The 3 x 3 products are lazy: Eigen would send an N x 3 by 3 x 3 product through
// its general matrix product, several times slower at this size.
template <int N>
void RightMultiplyActive(const Transition& f, const Matrix21d& X, Matrix21d* Y) {
  const auto col = [&X](int k) { return X.block<N, 3>(0, k); };
  const auto out = [Y](int k) { return Y->block<N, 3>(0, k); };
  out(kTh) =
      col(kTh).lazyProduct(f.F_th_th.transpose()) + col(kBw).lazyProduct(f.F_th_bw.transpose());
  Y->block<N, 6>(0, kBa) = X.block<N, 6>(0, kBa);
  const double dt = f.dt, c2 = dt * dt * kInverseFactorial[2],
               c3 = dt * dt * dt * kInverseFactorial[3];
  if constexpr (N == 21) {  // column r of the chain: the sum over c >= r of dt^(c-r) / (c-r)! col c
    out(kP) = col(kP) + dt * col(kV) + c2 * col(kA) + c3 * col(kJ);
    out(kV) = col(kV) + dt * col(kA) + c2 * col(kJ);
    out(kA) = col(kA) + dt * col(kJ);
    out(kJ) = col(kJ);
  } else if constexpr (N == 18) {
    out(kP) = col(kP) + dt * col(kV) + c2 * col(kA);
    out(kV) = col(kV) + dt * col(kA);
    out(kA) = col(kA);
  } else {
    // The velocity's change through the attitude and the biases, and half of it over dt.
    const Eigen::Matrix<double, N, 3> dv = col(kTh).lazyProduct(f.F_v_th.transpose()) +
                                           col(kBa).lazyProduct(f.F_v_ba.transpose()) +
                                           col(kBw).lazyProduct(f.F_v_bw.transpose());
    out(kP) = col(kP) + dt * col(kV) + (0.5 * dt) * dv;
    out(kV) = col(kV) + dv;
  }
}

// The inactive states' rows and columns of a result (RightMultiplyActive leaves them as they
// were).
template <int N>
void ZeroInactive(Matrix21d* Y) {
  Y->bottomRows<21 - N>().setZero();
  Y->topRightCorner<N, 21 - N>().setZero();
}

// Calls fn(std::integral_constant<int, N>()) with N = active_states, so that the sizes are
// fixed at compile time.
template <class Fn>
void WithActiveStates(int active_states, Fn&& fn) {
  switch (active_states) {
    case 15:
      return fn(std::integral_constant<int, 15>());
    case 18:
      return fn(std::integral_constant<int, 18>());
    default:
      return fn(std::integral_constant<int, 21>());
  }
}

void RightMultiplyByTransposed(const Transition& f, const Matrix21d& X, Matrix21d* Y) {
  WithActiveStates(f.active_states, [&](auto n) {
    RightMultiplyActive<decltype(n)::value>(f, X, Y);
    ZeroInactive<decltype(n)::value>(Y);
  });
}

// P1 = F P0 F^T on the active states.
template <int N>
void PropagateCovariance(const Transition& f, const Matrix21d& P0, Matrix21d* P1) {
  Matrix21d B, Bt;
  RightMultiplyActive<N>(f, P0, &B);                               // P F^T
  Bt.topLeftCorner<N, N>() = B.topLeftCorner<N, N>().transpose();  // F P: all the next pass reads
  RightMultiplyActive<N>(f, Bt, P1);                               // F P F^T
  ZeroInactive<N>(P1);
}

void PropagateWithTransition(const EkfState& x0, const Eigen::Vector3d& U_w_mean,
                             const Eigen::Vector3d& U_a_mean, double dt, const Eigen::Vector3d& W_g,
                             AccelerationModel model, EkfState* x1, Transition* f) {
  const Eigen::Vector3d w = U_w_mean - x0.U_b_w;
  const Eigen::Vector3d phi = w * dt;
  x1->W_q_U = (x0.W_q_U * QuatExp(phi)).normalized();
  x1->U_b_a = x0.U_b_a;
  x1->U_b_w = x0.U_b_w;
  f->dt = dt;
  f->F_th_th = ExpSo3(-phi);
  f->F_th_bw = -RightJacobianSo3(phi) * dt;
  f->chain_order = ChainOrder(model);
  f->active_states = ActiveStates(model);
  if (f->chain_order > 0) {
    // Without a jerk state the jerk is zero.
    const Eigen::Vector3d j = f->chain_order == 4 ? x0.W_j_U : Eigen::Vector3d::Zero();
    const double dt2 = dt * dt;
    x1->W_p_U = x0.W_p_U + x0.W_v_U * dt + (0.5 * dt2) * x0.W_a_U + (dt2 * dt / 6.0) * j;
    x1->W_v_U = x0.W_v_U + x0.W_a_U * dt + (0.5 * dt2) * j;
    x1->W_a_U = x0.W_a_U + j * dt;
    x1->W_j_U = j;
    return;
  }
  const Eigen::Vector3d a = U_a_mean - x0.U_b_a;
  const Eigen::Matrix3d R0 = x0.W_q_U.toRotationMatrix();
  // The specific force acts at the mid-interval attitude.
  const Eigen::Matrix3d R_mid = R0 * ExpSo3(0.5 * phi);
  const Eigen::Vector3d W_acc = R_mid * a + W_g;
  x1->W_p_U = x0.W_p_U + x0.W_v_U * dt + 0.5 * W_acc * dt * dt;
  x1->W_v_U = x0.W_v_U + W_acc * dt;
  x1->W_a_U = W_acc;
  x1->W_j_U.setZero();
  // R_mid = R0 Exp(phi/2): a perturbation of R0 reaches R_mid as Exp(-phi/2) dtheta0, and the
  // gyro bias turns the half step by -Jr(phi/2) db_w dt/2.
  const Eigen::Matrix3d Rmid_a = R_mid * Hat(a);
  const Eigen::Matrix3d F_mid = ExpSo3(-0.5 * phi);  // dtheta0 seen at the mid attitude
  f->F_v_th = -Rmid_a * F_mid * dt;
  f->F_v_ba = -R_mid * dt;
  f->F_v_bw = Rmid_a * RightJacobianSo3(0.5 * phi) * (0.5 * dt * dt);
}

}  // namespace

int ChainOrder(AccelerationModel model) {
  switch (model) {
    case AccelerationModel::kStateWithJerkPrior:
      return 3;
    case AccelerationModel::kStateWithSnapPrior:
      return 4;
    default:
      return 0;
  }
}

int ActiveStates(AccelerationModel model) {
  const int order = ChainOrder(model);
  return order == 0 ? 15 : order == 3 ? 18 : 21;
}

const char* AccelerationModelName(AccelerationModel model) {
  switch (model) {
    case AccelerationModel::kStateWithJerkPrior:
      return "acceleration-state";
    case AccelerationModel::kStateWithSnapPrior:
      return "jerk-state";
    default:
      return "imu-input";
  }
}

const char* AccelerationModelNames() { return "imu-input, acceleration-state or jerk-state"; }

bool ParseAccelerationModel(const std::string& name, AccelerationModel* model) {
  if (name == "imu-input") {
    *model = AccelerationModel::kImuInput;
  } else if (name == "acceleration-state") {
    *model = AccelerationModel::kStateWithJerkPrior;
  } else if (name == "jerk-state") {
    *model = AccelerationModel::kStateWithSnapPrior;
  } else {
    return false;
  }
  return true;
}

Pose ImuPose(const EkfState& x) {
  Pose W_T_U = Pose::Identity();
  W_T_U.linear() = x.W_q_U.normalized().toRotationMatrix();
  W_T_U.translation() = x.W_p_U;
  return W_T_U;
}

void SetImuPose(const Pose& W_T_U, EkfState* x) {
  x->W_p_U = W_T_U.translation();
  x->W_q_U = Eigen::Quaterniond(W_T_U.linear()).normalized();
}

void PropagateNominal(const EkfState& x0, const Eigen::Vector3d& U_w_mean,
                      const Eigen::Vector3d& U_a_mean, double dt, const Eigen::Vector3d& W_g,
                      AccelerationModel model, EkfState* x1, Matrix21d* F_dx1_dx0) {
  Transition f;
  PropagateWithTransition(x0, U_w_mean, U_a_mean, dt, W_g, model, x1, &f);
  if (F_dx1_dx0) {
    Matrix21d Ft;
    RightMultiplyByTransposed(f, Matrix21d::Identity(), &Ft);
    *F_dx1_dx0 = Ft.transpose();
  }
}

Eigen::Vector3d PredictSpecificForce(const EkfState& x, const Eigen::Vector3d& W_g,
                                     Eigen::Matrix<double, 3, 21>* J_z_dx) {
  const Eigen::Matrix3d R = x.W_q_U.toRotationMatrix();
  const Eigen::Vector3d U_f = R.transpose() * (x.W_a_U - W_g);
  if (J_z_dx) {
    // R^T = (R_hat Exp(dtheta))^T ~ (I - [dtheta]x) R_hat^T, so d(U_f)/d(dtheta) = [U_f]x.
    J_z_dx->setZero();
    J_z_dx->block<3, 3>(0, kTh) = Hat(U_f);
    J_z_dx->block<3, 3>(0, kBa).setIdentity();
    J_z_dx->block<3, 3>(0, kA) = R.transpose();
  }
  return U_f + x.U_b_a;
}

Eigen::Vector3d PredictMarkerPosition(const EkfState& x, const Eigen::Vector3d& U_p,
                                      Eigen::Matrix<double, 3, 21>* J_z_dx) {
  const Eigen::Matrix3d R = x.W_q_U.toRotationMatrix();
  if (J_z_dx) {
    J_z_dx->setZero();
    J_z_dx->block<3, 3>(0, kP).setIdentity();
    J_z_dx->block<3, 3>(0, kTh) = -R * Hat(U_p);
  }
  return x.W_p_U + R * U_p;
}

EkfState BoxPlus(const EkfState& x, const Vector21d& dx) {
  EkfState y = x;
  y.W_p_U += dx.segment<3>(kP);
  y.W_q_U = (x.W_q_U * QuatExp<double>(dx.segment<3>(kTh))).normalized();
  y.W_v_U += dx.segment<3>(kV);
  y.U_b_a += dx.segment<3>(kBa);
  y.U_b_w += dx.segment<3>(kBw);
  y.W_a_U += dx.segment<3>(kA);
  y.W_j_U += dx.segment<3>(kJ);
  return y;
}

void PropagateWithCovariance(const EkfState& x0, const Matrix21d& P0,
                             const Eigen::Vector3d& U_w_mean, const Eigen::Vector3d& U_a_mean,
                             double dt, const Eigen::Vector3d& W_g, AccelerationModel model,
                             const EkfProcessNoise& noise, EkfState* x1, Matrix21d* P1) {
  Transition f;
  PropagateWithTransition(x0, U_w_mean, U_a_mean, dt, W_g, model, x1, &f);
  WithActiveStates(f.active_states,
                   [&](auto n) { PropagateCovariance<decltype(n)::value>(f, P0, P1); });

  const double qg = noise.gyro_noise_density * noise.gyro_noise_density;
  const double qba = noise.accel_bias_walk * noise.accel_bias_walk;
  const double qbw = noise.gyro_bias_walk * noise.gyro_bias_walk;
  P1->block<3, 3>(kTh, kTh).diagonal().array() += qg * dt;
  P1->block<3, 3>(kBa, kBa).diagonal().array() += qba * dt;
  P1->block<3, 3>(kBw, kBw).diagonal().array() += qbw * dt;
  auto add = [P1](int i, int j, double q) {
    P1->block<3, 3>(i, j).diagonal().array() += q;
    if (i != j) P1->block<3, 3>(j, i).diagonal().array() += q;
  };
  if (f.chain_order == 0) {
    // White noise of the specific force, integrated once and twice.
    const double qa = noise.accel_noise_density * noise.accel_noise_density;
    add(kP, kP, qa * dt * dt * dt / 3.0);
    add(kP, kV, qa * dt * dt / 2.0);
    add(kV, kV, qa * dt);
    return;
  }
  // White noise of density q on the chain's last derivative, integrated: with m_r the number of
  // integrations from the noise to state r, Q_rc = q dt^(m_r+m_c+1) / (m_r! m_c! (m_r+m_c+1)).
  const int n = f.chain_order;
  const double density = n == 3 ? noise.jerk_density : noise.snap_density;
  const double q = density * density;
  double dt_pow[8] = {1.0};
  for (int k = 1; k < 2 * n; ++k) dt_pow[k] = dt_pow[k - 1] * dt;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) {
      const int mr = n - 1 - r, mc = n - 1 - c, m = mr + mc + 1;
      add(kChain[r], kChain[c], q * dt_pow[m] * kInverseFactorial[mr] * kInverseFactorial[mc] / m);
    }
  }
}

void MirrorLowerTriangle(Matrix21d* P) {
  for (int c = 1; c < 21; ++c) {
    for (int r = 0; r < c; ++r) (*P)(r, c) = (*P)(c, r);
  }
}

}  // namespace mocomp
