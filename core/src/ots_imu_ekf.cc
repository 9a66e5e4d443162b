#include "mocomp/core/ots_imu_ekf.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/latency_span.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

// Error-state indices.
constexpr int kP = 0, kTh = 3, kV = 6, kBa = 9, kBw = 12, kA = 15, kJ = 18;

// The states of the integrator chain p, v, a, j (the first `order` of them are estimated when
// the acceleration is a state) and 1 / n!.
constexpr int kChain[4] = {kP, kV, kA, kJ};
constexpr double kInverseFactorial[8] = {1.0,      1.0,       1.0 / 2,   1.0 / 6,
                                         1.0 / 24, 1.0 / 120, 1.0 / 720, 1.0 / 5040};

// The number of chain states a model estimates: 0 with the IMU as input (p and v are driven by
// the specific force), 3 with a white-jerk prior, 4 with a white-snap prior.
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

// The non-identity blocks of the error-state transition of one IMU step. With the IMU as input
// the position and velocity depend on the attitude and the biases through the specific force;
// with the acceleration as a state they depend on the chain's higher derivatives alone.
struct Transition {
  Eigen::Matrix3d F_p_th, F_p_ba, F_p_bw, F_v_th, F_v_ba, F_v_bw, F_th_th, F_th_bw;
  double dt;
  int chain_order;
};

// Y = X F^T for the block structure of F. X and Y must differ. F P F^T of a symmetric P is
// formed as (P F^T)^T F^T: two passes over column blocks, which are contiguous in Eigen's
// column-major storage (row blocks, of F X, are strided).
void RightMultiplyByTransposed(const Transition& f, const Matrix21d& X, Matrix21d* Y) {
  const auto col = [&X](int k) { return X.middleCols<3>(k); };
  Y->middleCols<3>(kTh) = col(kTh) * f.F_th_th.transpose() + col(kBw) * f.F_th_bw.transpose();
  Y->middleCols<6>(kBa) = X.middleCols<6>(kBa);
  const double dt = f.dt, c2 = dt * dt * kInverseFactorial[2],
               c3 = dt * dt * dt * kInverseFactorial[3];
  switch (f.chain_order) {
    case 4:  // column r of the chain: the sum over c >= r of dt^(c-r) / (c-r)! times column c
      Y->middleCols<3>(kP) = col(kP) + dt * col(kV) + c2 * col(kA) + c3 * col(kJ);
      Y->middleCols<3>(kV) = col(kV) + dt * col(kA) + c2 * col(kJ);
      Y->middleCols<3>(kA) = col(kA) + dt * col(kJ);
      Y->middleCols<3>(kJ) = col(kJ);
      return;
    case 3:
      Y->middleCols<3>(kP) = col(kP) + dt * col(kV) + c2 * col(kA);
      Y->middleCols<3>(kV) = col(kV) + dt * col(kA);
      Y->middleCols<3>(kA) = col(kA);
      Y->middleCols<3>(kJ).setZero();
      return;
    default:
      break;
  }
  Y->middleCols<3>(kP) = col(kP) + dt * col(kV) + col(kTh) * f.F_p_th.transpose() +
                         col(kBa) * f.F_p_ba.transpose() + col(kBw) * f.F_p_bw.transpose();
  Y->middleCols<3>(kV) = col(kV) + col(kTh) * f.F_v_th.transpose() +
                         col(kBa) * f.F_v_ba.transpose() + col(kBw) * f.F_v_bw.transpose();
  Y->middleCols<6>(kA).setZero();  // outputs, not estimated states
}

// An update's P - K S K^T is symmetric but for rounding: the lower triangle is copied up.
void MirrorLowerTriangle(Matrix21d* P) {
  for (int c = 1; c < 21; ++c) {
    for (int r = 0; r < c; ++r) (*P)(r, c) = (*P)(c, r);
  }
}

Eigen::Quaterniond QuatExp(const Eigen::Vector3d& phi) {
  const double a = phi.norm();
  if (a < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  const Eigen::Vector3d axis = phi / a;
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, axis));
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
  f->F_p_th = 0.5 * f->F_v_th * dt;
  f->F_p_ba = 0.5 * f->F_v_ba * dt;
  f->F_v_bw = Rmid_a * RightJacobianSo3(0.5 * phi) * (0.5 * dt * dt);
  f->F_p_bw = 0.5 * f->F_v_bw * dt;
}

}  // namespace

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

Vector15d OtsImuEkfOptions::InitialSigmas() const {
  Vector15d sigma;
  sigma << Eigen::Vector3d::Constant(init_sigma_p_m),
      Eigen::Vector3d::Constant(init_sigma_theta_rad), Eigen::Vector3d::Constant(init_sigma_v_mps),
      Eigen::Vector3d::Constant(init_sigma_ba_mps2), Eigen::Vector3d::Constant(init_sigma_bw_radps);
  return sigma;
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
  y.W_q_U = (x.W_q_U * QuatExp(dx.segment<3>(kTh))).normalized();
  y.W_v_U += dx.segment<3>(kV);
  y.U_b_a += dx.segment<3>(kBa);
  y.U_b_w += dx.segment<3>(kBw);
  y.W_a_U += dx.segment<3>(kA);
  y.W_j_U += dx.segment<3>(kJ);
  return y;
}

void OtsImuEkfOptions::SetOtsLatency(double latency_s) { ots_latency_s = latency_s; }

double OtsImuEkfOptions::BufferSpan() const { return LatencySpan(ots_latency_s, buffer_s); }

bool OtsImuEkfOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(gyro_noise_density > 0.0 && accel_noise_density > 0.0 && gyro_bias_walk >= 0.0 &&
        accel_bias_walk >= 0.0)) {
    return fail("IMU noise densities must be positive and bias walks >= 0");
  }
  if (!(imu_rate_hz > 0.0)) return fail("imu_rate_hz must be positive");
  if (acceleration_model != AccelerationModel::kImuInput &&
      acceleration_model != AccelerationModel::kStateWithJerkPrior &&
      acceleration_model != AccelerationModel::kStateWithSnapPrior) {
    return fail("unknown acceleration_model");
  }
  if (!(jerk_density > 0.0)) return fail("jerk_density must be positive");
  if (!(snap_density > 0.0)) return fail("snap_density must be positive");
  if (!(ots_latency_s >= 0.0)) return fail("ots_latency_s must be >= 0");
  if (!(noise_lateral_m > 0.0 && noise_along_m > 0.0)) return fail("OTS noise must be positive");
  if (!(quality_min >= 0.0 && quality_min <= 1.0)) return fail("quality_min must be in [0, 1]");
  if (!(gate_chi2 > 0.0)) return fail("gate_chi2 must be positive");
  if (!(buffer_s > 0.0)) return fail("buffer_s must be positive");
  if (reacquire_after_frames < 0) return fail("reacquire_after_frames must be >= 0");
  if (target.markers.size() < 3 ||
      static_cast<int>(target.markers.size()) > OtsFrame::kMaxMarkers) {
    return fail("the target needs 3 to 16 markers");
  }
  for (const auto& m : target.markers) {
    if (!m.allFinite()) return fail("marker geometry has non-finite entries");
  }
  if (!O_T_U.matrix().allFinite() || !W_g.allFinite()) return fail("O_T_U and W_g must be finite");
  if (!(init_sigma_p_m > 0.0 && init_sigma_theta_rad > 0.0 && init_sigma_v_mps > 0.0 &&
        init_sigma_ba_mps2 > 0.0 && init_sigma_bw_radps > 0.0 && init_sigma_a_mps2 > 0.0 &&
        init_sigma_j_mps3 > 0.0)) {
    return fail("initial sigmas must be positive");
  }
  return true;
}

OtsImuEkf::OtsImuEkf(const OtsImuEkfOptions& options) : options_(options) {
  ThrowUnlessValid(options_, "OtsImuEkfOptions");
  U_T_O_ = Inverse(options_.O_T_U);
  for (const auto& m : options_.target.markers) U_markers_.push_back(U_T_O_ * m);
  noise_ = MarkerNoiseModel(options_.noise_lateral_m, options_.noise_along_m, options_.W_cameras);
  // IMU samples plus one inserted entry per OTS frame (up to 120 Hz) over the buffer length.
  capacity_ = static_cast<int>(std::ceil(options_.BufferSpan() * (options_.imu_rate_hz + 120.0))) + 16;
  buffer_.resize(capacity_);
  pending_.reserve(8);
}

double OtsImuEkf::time_s() const { return size_ ? At(size_ - 1).t_s : std::nan(""); }
const EkfState& OtsImuEkf::state() const { return At(std::max(0, size_ - 1)).x; }
const Matrix21d& OtsImuEkf::covariance() const { return At(std::max(0, size_ - 1)).P; }

Pose OtsImuEkf::W_T_O() const { return ImuPose(state()) * U_T_O_; }

Eigen::Vector3d OtsImuEkf::AngularRate() const {
  return size_ ? Eigen::Vector3d(At(size_ - 1).U_w - state().U_b_w) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d OtsImuEkf::PredictMarker(int j) const {
  return PredictMarkerPosition(state(), U_markers_[j]);
}

void OtsImuEkf::Propagate(const Entry& from, Entry* to) const {
  const double dt = to->t_s - from.t_s;
  Transition f;
  // Inputs averaged over the interval (trapezoidal).
  PropagateWithTransition(from.x, 0.5 * (from.U_w + to->U_w), 0.5 * (from.U_a + to->U_a), dt,
                          options_.W_g, options_.acceleration_model, &to->x, &f);
  Matrix21d B;
  RightMultiplyByTransposed(f, from.P, &B);  // P F^T
  const Matrix21d Bt = B.transpose();        // F P
  RightMultiplyByTransposed(f, Bt, &to->P);  // F P F^T

  const double qg = options_.gyro_noise_density * options_.gyro_noise_density;
  const double qba = options_.accel_bias_walk * options_.accel_bias_walk;
  const double qbw = options_.gyro_bias_walk * options_.gyro_bias_walk;
  to->P.block<3, 3>(kTh, kTh).diagonal().array() += qg * dt;
  to->P.block<3, 3>(kBa, kBa).diagonal().array() += qba * dt;
  to->P.block<3, 3>(kBw, kBw).diagonal().array() += qbw * dt;
  auto add = [&](int i, int j, double q) {
    to->P.block<3, 3>(i, j).diagonal().array() += q;
    if (i != j) to->P.block<3, 3>(j, i).diagonal().array() += q;
  };
  if (f.chain_order == 0) {
    // White noise of the specific force, integrated once and twice.
    const double qa = options_.accel_noise_density * options_.accel_noise_density;
    add(kP, kP, qa * dt * dt * dt / 3.0);
    add(kP, kV, qa * dt * dt / 2.0);
    add(kV, kV, qa * dt);
    return;
  }
  // White noise of density q on the chain's last derivative, integrated: with m_r the number of
  // integrations from the noise to state r, Q_rc = q dt^(m_r+m_c+1) / (m_r! m_c! (m_r+m_c+1)).
  const int n = f.chain_order;
  const double density = n == 3 ? options_.jerk_density : options_.snap_density;
  const double q = density * density;
  double dt_pow[8] = {1.0};
  for (int k = 1; k < 2 * n; ++k) dt_pow[k] = dt_pow[k - 1] * dt;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) {
      const int mr = n - 1 - r, mc = n - 1 - c, m = mr + mc + 1;
      add(kChain[r], kChain[c], q * dt_pow[m] * kInverseFactorial[mr] * kInverseFactorial[mc] / m);
    }
  }
  if (to->imu_sample) FuseAccelerometer(to);
}

void OtsImuEkf::FuseAccelerometer(Entry* e) const {
  Eigen::Matrix<double, 3, 21> H;
  const Eigen::Vector3d r = e->U_a - PredictSpecificForce(e->x, options_.W_g, &H);
  // H = [0, H_th, 0, I, 0, H_a, 0]: only three column blocks are used.
  const Eigen::Matrix3d H_th = H.block<3, 3>(0, kTh), H_a = H.block<3, 3>(0, kA);
  const Eigen::Matrix<double, 21, 3> PHt = e->P.middleCols<3>(kTh) * H_th.transpose() +
                                           e->P.middleCols<3>(kBa) +
                                           e->P.middleCols<3>(kA) * H_a.transpose();
  // The white noise of one sample: the density over the accelerometer's bandwidth.
  const double r_var =
      options_.accel_noise_density * options_.accel_noise_density * options_.imu_rate_hz;
  Eigen::Matrix3d S =
      H_th * PHt.middleRows<3>(kTh) + PHt.middleRows<3>(kBa) + H_a * PHt.middleRows<3>(kA);
  S.diagonal().array() += r_var;
  const Eigen::Matrix<double, 21, 3> K = PHt * S.inverse();
  e->x = BoxPlus(e->x, K * r);
  e->P.noalias() -= K.lazyProduct(PHt.transpose());
  MirrorLowerTriangle(&e->P);
}

bool OtsImuEkf::AddImu(const ImuSample& s) {
  if (!std::isfinite(s.t_s) || !s.U_w.allFinite() || !s.U_a.allFinite() ||
      (size_ > 0 && !(s.t_s > At(size_ - 1).t_s))) {
    ++counters_.imu_rejected;
    return false;
  }
  ++counters_.imu_samples;
  Entry e;
  e.t_s = s.t_s;
  e.U_w = s.U_w;
  e.U_a = s.U_a;
  e.imu_sample = true;
  if (initialised_) Propagate(At(size_ - 1), &e);
  InsertAfter(size_ - 1, e);
  ProcessPending();
  return true;
}

bool OtsImuEkf::InsertAfter(int k, const Entry& e) {
  if (size_ == capacity_) {  // forget the oldest entry
    head_ = (head_ + 1) % capacity_;
    --size_;
    --k;
    if (k < -1) return false;
  }
  for (int i = size_; i > k + 1; --i) At(i) = At(i - 1);
  At(k + 1) = e;
  ++size_;
  return true;
}

int OtsImuEkf::FindIndex(double t) const {
  int lo = 0, hi = size_ - 1;
  if (size_ == 0 || t < At(0).t_s) return -1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (At(mid).t_s <= t) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  return lo;
}

void OtsImuEkf::RepropagateFrom(int k) {
  for (int i = k + 1; i < size_; ++i) Propagate(At(i - 1), &At(i));
}

void OtsImuEkf::ProcessPending() {
  while (!pending_.empty() && size_ > 0 &&
         pending_.front().t_rx_s - options_.ots_latency_s <= At(size_ - 1).t_s) {
    const OtsFrame f = pending_.front();
    pending_.erase(pending_.begin());
    AddOtsFrame(f);
  }
}

bool OtsImuEkf::Initialise(const OtsFrame& frame, double t_phys) {
  const PointSetFitResult fit =
      FitPointSet(options_.target, frame.markers.data(), frame.num_markers, options_.quality_min);
  if (!fit.ok) return false;
  const int k = FindIndex(t_phys);
  const Entry& before = At(k);
  const bool at_sample = std::abs(t_phys - before.t_s) < 1e-9;
  Entry e = InputsAt(before, k + 1 < size_ ? &At(k + 1) : nullptr, at_sample ? before.t_s : t_phys);
  e.imu_sample = at_sample && before.imu_sample;
  StartFrom(fit.W_T_body, &e);
  if (at_sample) {
    At(k) = e;
  } else if (!InsertAfter(k, e)) {
    return false;
  }
  const int anchor = FindIndex(t_phys);
  initialised_ = true;
  last_fused_t_ = t_phys;
  RepropagateFrom(anchor);
  return true;
}

OtsImuEkf::Entry OtsImuEkf::InputsAt(const Entry& before, const Entry* after, double t_s) {
  Entry e;
  e.t_s = t_s;
  e.U_w = before.U_w;
  e.U_a = before.U_a;
  if (after && t_s != before.t_s) {
    const double s = (t_s - before.t_s) / (after->t_s - before.t_s);
    e.U_w += s * (after->U_w - before.U_w);
    e.U_a += s * (after->U_a - before.U_a);
  }
  return e;
}

void OtsImuEkf::StartFrom(const Pose& W_T_O, Entry* e) const {
  SetImuPose(W_T_O * options_.O_T_U, &e->x);
  e->x.W_v_U.setZero();
  e->x.W_a_U.setZero();
  e->x.W_j_U.setZero();
  e->P.setZero();
  e->P.topLeftCorner<15, 15>() = options_.InitialSigmas().cwiseAbs2().asDiagonal();
  const int order = ChainOrder(options_.acceleration_model);
  if (order >= 3) {
    e->P.block<3, 3>(kA, kA).diagonal().setConstant(options_.init_sigma_a_mps2 *
                                                    options_.init_sigma_a_mps2);
  }
  if (order >= 4) {
    e->P.block<3, 3>(kJ, kJ).diagonal().setConstant(options_.init_sigma_j_mps3 *
                                                    options_.init_sigma_j_mps3);
  }
}

OtsImuEkf::MarkerInnovation OtsImuEkf::Innovate(const Entry& e, const MarkerObservation& o) const {
  MarkerInnovation in;
  Eigen::Matrix<double, 3, 21> H;
  in.r = o.W_p - PredictMarkerPosition(e.x, U_markers_[o.marker], &H);
  // H = [I, H_th, 0, 0, 0, 0, 0]: only the first six columns are used.
  const Eigen::Matrix3d H_th = H.block<3, 3>(0, kTh);
  in.PHt = e.P.middleCols<3>(kP) + e.P.middleCols<3>(kTh) * H_th.transpose();
  const Eigen::Matrix3d S =
      in.PHt.middleRows<3>(kP) + H_th * in.PHt.middleRows<3>(kTh) + noise_.Covariance(o.W_p);
  in.S_inv = S.inverse();
  in.nis = in.r.dot(in.S_inv * in.r);
  return in;
}

bool OtsImuEkf::MostMarkersOutsideTheGate(const OtsFrame& frame, const Entry& e) const {
  int usable = 0, outside = 0;
  for (int m = 0; m < frame.num_markers; ++m) {
    const MarkerObservation& o = frame.markers[m];
    if (!IsUsableMarker(o, static_cast<int>(U_markers_.size()), options_.quality_min)) continue;
    ++usable;
    if (!(Innovate(e, o).nis <= options_.gate_chi2)) ++outside;
  }
  return usable >= 3 && 2 * outside > usable;
}

FrameResult OtsImuEkf::Fuse(const OtsFrame& frame, double t_phys) {
  // The anchor: the state at the frame's physical time, splitting the IMU interval there.
  const int k = FindIndex(t_phys);
  int anchor = k;
  if (std::abs(t_phys - At(k).t_s) > 1e-9) {
    const Entry& before = At(k);
    Entry e = InputsAt(before, &At(k + 1), t_phys);
    Propagate(before, &e);
    if (!InsertAfter(k, e)) return FrameResult::kTooOld;
    anchor = FindIndex(t_phys);
  }
  Entry& a = At(anchor);
  double nis_sum = 0.0;
  int used = 0, usable = 0;
  // A reflection takes one marker's place; when most of a frame's markers disagree with the
  // state, the frame is wrong as a whole (a clock glitch, a knock), and fusing the few that
  // pass one after the other would pull the state and its biases towards it.
  const bool frame_outside = MostMarkersOutsideTheGate(frame, a);
  for (int m = 0; m < frame.num_markers; ++m) {
    const MarkerObservation& o = frame.markers[m];
    if (!IsUsableMarker(o, static_cast<int>(U_markers_.size()), options_.quality_min)) {
      ++counters_.markers_dropped;
      continue;
    }
    ++usable;
    const MarkerInnovation in = frame_outside ? MarkerInnovation() : Innovate(a, o);
    if (frame_outside || !(in.nis <= options_.gate_chi2)) {
      ++counters_.markers_gated;
      continue;
    }
    const Eigen::Matrix<double, 21, 3> K = in.PHt * in.S_inv;
    const Vector21d dx = K * in.r;
    a.P.noalias() -= K.lazyProduct(in.PHt.transpose());
    MirrorLowerTriangle(&a.P);
    a.x = BoxPlus(a.x, dx);
    nis_sum += in.nis;
    ++used;
    ++counters_.markers_used;
  }
  if (used == 0) {
    // Fewer than 3 usable markers cannot restart the filter; they neither count nor reset.
    if (usable >= 3 && options_.reacquire_after_frames > 0 &&
        ++gated_frames_in_a_row_ >= options_.reacquire_after_frames) {
      const PointSetFitResult fit = FitPointSet(options_.target, frame.markers.data(),
                                                frame.num_markers, options_.quality_min);
      if (fit.ok) {
        StartFrom(fit.W_T_body, &a);
        gated_frames_in_a_row_ = 0;
        last_fused_t_ = t_phys;
        ++counters_.reacquisitions;
        RepropagateFrom(anchor);
        return FrameResult::kReacquired;
      }
    }
    ++counters_.frames_without_markers;
    return FrameResult::kNoUsableMarker;
  }
  gated_frames_in_a_row_ = 0;
  last_nis_ = nis_sum;
  last_nis_dof_ = 3 * used;
  last_fused_t_ = t_phys;
  ++counters_.frames_fused;
  RepropagateFrom(anchor);
  return FrameResult::kFused;
}

FrameResult OtsImuEkf::AddOtsFrame(const OtsFrame& frame) {
  if (!std::isfinite(frame.t_rx_s) || frame.num_markers < 0 ||
      frame.num_markers > OtsFrame::kMaxMarkers) {
    return FrameResult::kNotFinite;
  }
  double t_phys = frame.t_rx_s - options_.ots_latency_s;
  // A frame within a nanosecond of a buffered entry is fused at that entry: no near-empty
  // interval, and the same result whichever side of it rounding puts the frame.
  const int k = FindIndex(t_phys);
  if (k + 1 < size_ && At(k + 1).t_s - t_phys < 1e-9) {
    t_phys = At(k + 1).t_s;
  } else if (k >= 0 && t_phys - At(k).t_s < 1e-9) {
    t_phys = At(k).t_s;
  }
  if (size_ == 0 || t_phys > At(size_ - 1).t_s) {
    if (pending_.size() == pending_.capacity()) {
      pending_.erase(pending_.begin());
      ++counters_.frames_pending_dropped;
    }
    pending_.push_back(frame);
    return FrameResult::kPending;
  }
  if (t_phys < At(0).t_s) {
    ++counters_.frames_too_old;
    return FrameResult::kTooOld;
  }
  if (!initialised_) {
    return Initialise(frame, t_phys) ? FrameResult::kInitialised : FrameResult::kWaitingForInit;
  }
  if (!(t_phys > last_fused_t_)) {
    ++counters_.frames_out_of_order;
    return FrameResult::kOutOfOrder;
  }
  return Fuse(frame, t_phys);
}

}  // namespace mocomp
