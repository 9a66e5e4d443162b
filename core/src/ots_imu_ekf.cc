#include "mocomp/core/ots_imu_ekf.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/latency_span.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

using ekf::kA, ekf::kBa, ekf::kJ, ekf::kP, ekf::kTh;

// The Kalman update of the accelerometer's sample on the first N error states (the others' rows
// and columns of P are zero). H = [0, H_th, 0, I, 0, H_a, 0]: only three column blocks are used;
// the products are lazy (Eigen's general product is several times slower at 3 x 3 depth).
template <int N>
void FuseSpecificForce(const Eigen::Vector3d& r, const Eigen::Matrix<double, 3, 21>& H,
                       double r_var, EkfBufferEntry* e) {
  const Eigen::Matrix3d H_th = H.block<3, 3>(0, kTh), H_a = H.block<3, 3>(0, kA);
  const auto P = e->P.topLeftCorner<N, N>();
  const Eigen::Matrix<double, N, 3> PHt =
      P.template middleCols<3>(kTh).lazyProduct(H_th.transpose()) + P.template middleCols<3>(kBa) +
      P.template middleCols<3>(kA).lazyProduct(H_a.transpose());
  Eigen::Matrix3d S = H_th * PHt.template middleRows<3>(kTh) + PHt.template middleRows<3>(kBa) +
                      H_a * PHt.template middleRows<3>(kA);
  S.diagonal().array() += r_var;
  const Eigen::Matrix<double, N, 3> K = PHt * S.inverse();
  Vector21d dx = Vector21d::Zero();
  dx.head<N>() = K * r;
  e->x = BoxPlus(e->x, dx);
  e->P.topLeftCorner<N, N>().noalias() -= K.lazyProduct(PHt.transpose());
  MirrorLowerTriangle(&e->P);
}

}  // namespace

Vector15d OtsImuEkfOptions::InitialSigmas() const {
  Vector15d sigma;
  sigma << Eigen::Vector3d::Constant(init_sigma_p_m),
      Eigen::Vector3d::Constant(init_sigma_theta_rad), Eigen::Vector3d::Constant(init_sigma_v_mps),
      Eigen::Vector3d::Constant(init_sigma_ba_mps2), Eigen::Vector3d::Constant(init_sigma_bw_radps);
  return sigma;
}

double OtsImuEkfOptions::BufferSpan() const { return LatencySpan(ots.latency_s, buffer_s); }

bool OtsImuEkfOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!NestedIsValid(imu, "imu", why)) return false;
  if (!(imu.gyro_noise_density > 0.0 && imu.accel_noise_density > 0.0)) {
    return fail("IMU noise densities must be positive");
  }
  if (!MotionModelOptions::IsValid(why)) return false;
  if (!NestedIsValid(ots, "ots", why)) return false;
  if (!(ots.noise_lateral_m > 0.0 && ots.noise_along_m > 0.0)) {
    return fail("OTS noise must be positive");
  }
  if (!(gate_chi2 > 0.0)) return fail("gate_chi2 must be positive");
  if (!(buffer_s > 0.0)) return fail("buffer_s must be positive");
  if (reacquire_after_frames < 0) return fail("reacquire_after_frames must be >= 0");
  if (!(max_covariance_inflation >= 1.0)) return fail("max_covariance_inflation must be >= 1");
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

namespace {

// IMU samples plus one inserted entry per OTS frame (up to 120 Hz) over the buffer's span. With
// a bank the members buffer; the bank's own filter keeps only the mixture.
int BufferCapacity(const OtsImuEkfOptions& o) {
  ThrowUnlessValid(o, "OtsImuEkfOptions");
  if (!o.motion_bank.empty()) return 1;
  return static_cast<int>(std::ceil(o.BufferSpan() * (o.imu.rate_hz + 120.0))) + 16;
}

}  // namespace

OtsImuEkf::OtsImuEkf(const OtsImuEkfOptions& options)
    : options_(options), buffer_(BufferCapacity(options)) {
  U_T_O_ = Inverse(options_.O_T_U);
  for (const auto& m : options_.target.markers) U_markers_.push_back(U_T_O_ * m);
  noise_ = MarkerNoiseModel(options_.ots.noise_lateral_m, options_.ots.noise_along_m,
                            options_.ots.W_cameras);
  noise_scale_ = ProcessNoiseScale(options_.process_noise);
  ScaleProcessNoise();
  pending_.reserve(8);
  bank_.reserve(options_.motion_bank.size());
  for (const MotionPrior& prior : options_.motion_bank) bank_.push_back(OtsImuEkf(options_, prior));
  bank_weights_.assign(bank_.size(), 1.0 / std::max<size_t>(1, bank_.size()));
}

const OtsImuEkf::Entry& OtsImuEkf::Newest() const {
  return bank_.empty() ? buffer_.At(std::max(0, buffer_.size() - 1)) : mixed_;
}

double OtsImuEkf::time_s() const {
  if (!bank_.empty()) return bank_.front().time_s();
  return buffer_.size() ? buffer_.At(buffer_.size() - 1).t_s : std::nan("");
}
const EkfState& OtsImuEkf::state() const { return Newest().x; }
const Matrix21d& OtsImuEkf::covariance() const {
  if (mixed_covariance_stale_) MixCovariance();
  return Newest().P;
}

Pose OtsImuEkf::W_T_O() const { return ImuPose(state()) * U_T_O_; }

Eigen::Vector3d OtsImuEkf::W_p_O_AtLastFrame() const {
  if (!bank_.empty()) {
    Eigen::Vector3d W_p = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < bank_.size(); ++k) {
      W_p += bank_weights_[k] * bank_[k].W_p_O_AtLastFrame();
    }
    return W_p;
  }
  const int k = initialised_ ? buffer_.FindIndex(last_fused_t_) : -1;
  if (k < 0 || std::abs(buffer_.At(k).t_s - last_fused_t_) > 1e-9) return W_T_O().translation();
  return (ImuPose(buffer_.At(k).x) * U_T_O_).translation();
}

Eigen::Vector3d OtsImuEkf::AngularRate() const {
  return std::isfinite(time_s()) ? Eigen::Vector3d(Newest().U_w - state().U_b_w)
                                 : Eigen::Vector3d::Zero();
}

Eigen::Vector3d OtsImuEkf::PredictMarker(int j) const {
  return PredictMarkerPosition(state(), U_markers_[j]);
}

void OtsImuEkf::Propagate(const Entry& from, Entry* to) const {
  // Inputs averaged over the interval (trapezoidal).
  PropagateWithCovariance(from.x, from.P, 0.5 * (from.U_w + to->U_w), 0.5 * (from.U_a + to->U_a),
                          to->t_s - from.t_s, options_.W_g, options_.acceleration_model, noise_q_,
                          &to->x, &to->P);
  if (to->imu_sample && options_.acceleration_model != AccelerationModel::kImuInput) {
    FuseAccelerometer(to);
  }
}

void OtsImuEkf::FuseAccelerometer(Entry* e) const {
  Eigen::Matrix<double, 3, 21> H;
  const Eigen::Vector3d r = e->U_a - PredictSpecificForce(e->x, options_.W_g, &H);
  // The white noise of one sample: the density over the accelerometer's bandwidth.
  const double r_var =
      options_.imu.accel_noise_density * options_.imu.accel_noise_density * options_.imu.rate_hz;
  // Without a jerk state its rows and columns of P are zero: the update leaves them so.
  if (ActiveStates(options_.acceleration_model) == 18) {
    FuseSpecificForce<18>(r, H, r_var, e);
  } else {
    FuseSpecificForce<21>(r, H, r_var, e);
  }
}

bool OtsImuEkf::AddImu(const ImuSample& s) {
  if (!bank_.empty()) return BankAddImu(s);
  if (!std::isfinite(s.t_s) || !s.U_w.allFinite() || !s.U_a.allFinite() ||
      (buffer_.size() > 0 && !(s.t_s > buffer_.At(buffer_.size() - 1).t_s))) {
    ++counters_.imu_rejected;
    return false;
  }
  ++counters_.imu_samples;
  Entry& e = buffer_.Append();
  e.t_s = s.t_s;
  e.U_w = s.U_w;
  e.U_a = s.U_a;
  e.imu_sample = true;
  if (initialised_) {
    Propagate(buffer_.At(buffer_.size() - 2), &e);  // writes all of x and P
  } else {
    e.x = EkfState();
    e.P.setZero();
  }
  ProcessPending();
  return true;
}

void OtsImuEkf::RepropagateFrom(int k) {
  for (int i = k + 1; i < buffer_.size(); ++i) Propagate(buffer_.At(i - 1), &buffer_.At(i));
}

void OtsImuEkf::ProcessPending() {
  while (!pending_.empty() && options_.ots.CaptureTime(pending_.front().t_rx_s) <= time_s()) {
    const OtsFrame f = pending_.front();
    pending_.erase(pending_.begin());
    AddOtsFrame(f);
  }
}

bool OtsImuEkf::Initialise(const OtsFrame& frame, double t_phys) {
  const PointSetFitResult fit = FitPointSet(options_.target, frame.markers.data(),
                                            frame.num_markers, options_.ots.quality_min);
  if (!fit.ok) return false;
  const int k = buffer_.FindIndex(t_phys);
  const Entry& before = buffer_.At(k);
  const bool at_sample = std::abs(t_phys - before.t_s) < 1e-9;
  Entry e = InputsAt(before, k + 1 < buffer_.size() ? &buffer_.At(k + 1) : nullptr,
                     at_sample ? before.t_s : t_phys);
  e.imu_sample = at_sample && before.imu_sample;
  StartFrom(fit.W_T_body, &e);
  if (at_sample) {
    buffer_.At(k) = e;
  } else if (!buffer_.InsertAfter(k, e)) {
    return false;
  }
  const int anchor = buffer_.FindIndex(t_phys);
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
      in.PHt.middleRows<3>(kP) + H_th * in.PHt.middleRows<3>(kTh) + MarkerNoiseCovariance(o.W_p);
  in.S_inv = S.inverse();
  in.nis = in.r.dot(in.S_inv * in.r);
  return in;
}

Eigen::Matrix3d OtsImuEkf::MarkerNoiseCovariance(const Eigen::Vector3d& W_p) const {
  return noise_.Covariance(W_p, noise_scale_.marker_noise_scale_lateral(),
                           noise_scale_.marker_noise_scale_along());
}

bool OtsImuEkf::MostMarkersOutsideTheGate(const OtsFrame& frame, const Entry& e,
                                          int* usable_markers, double* capped_nis_sum) const {
  int usable = 0, outside = 0;
  double nis_sum = 0.0;
  for (int m = 0; m < frame.num_markers; ++m) {
    const MarkerObservation& o = frame.markers[m];
    if (!IsUsableMarker(o, static_cast<int>(U_markers_.size()), options_.ots.quality_min)) continue;
    ++usable;
    const double nis = Innovate(e, o).nis;
    if (!(nis <= options_.gate_chi2)) ++outside;
    nis_sum += std::min(nis, options_.gate_chi2);
  }
  if (usable_markers) *usable_markers = usable;
  if (capped_nis_sum) *capped_nis_sum = nis_sum;
  return 2 * outside > usable;
}

void OtsImuEkf::ScaleProcessNoise() {
  const double k = std::sqrt(noise_scale_.scale());
  noise_q_ = {k * options_.imu.gyro_noise_density, options_.imu.accel_noise_density,
              options_.imu.gyro_bias_walk,         options_.imu.accel_bias_walk,
              k * options_.jerk_density,           k * options_.snap_density};
  // With the acceleration as a state the accelerometer is a measurement, not process noise.
  if (options_.acceleration_model == AccelerationModel::kImuInput)
    noise_q_.accel_noise_density *= k;
}

bool OtsImuEkf::InflateUntilMostMarkersPass(const OtsFrame& frame, int usable_markers,
                                            Entry* e) const {
  const Matrix21d P0 = e->P;
  for (double factor = 4.0; factor <= options_.max_covariance_inflation; factor *= 4.0) {
    // D P D with D = sqrt(factor) on the motion states and 1 on the biases stays positive
    // definite and keeps the correlations. One or two markers do not determine the orientation:
    // inflated, it would take up what is the position's error.
    Vector21d d = Vector21d::Constant(std::sqrt(factor));
    d.segment<6>(kBa).setOnes();
    if (usable_markers < 3) d.segment<3>(kTh).setOnes();
    e->P = d.asDiagonal() * P0 * d.asDiagonal();
    if (!MostMarkersOutsideTheGate(frame, *e)) return true;
  }
  e->P = P0;
  return false;
}

FrameResult OtsImuEkf::Fuse(const OtsFrame& frame, double t_phys) {
  // The anchor: the state at the frame's physical time, splitting the IMU interval there.
  const int k = buffer_.FindIndex(t_phys);
  int anchor = k;
  if (std::abs(t_phys - buffer_.At(k).t_s) > 1e-9) {
    const Entry& before = buffer_.At(k);
    Entry e = InputsAt(before, &buffer_.At(k + 1), t_phys);
    Propagate(before, &e);
    if (!buffer_.InsertAfter(k, e)) return FrameResult::kTooOld;
    anchor = buffer_.FindIndex(t_phys);
  }
  Entry& a = buffer_.At(anchor);
  double nis_sum = 0.0;
  int used = 0;
  // A reflection takes one marker's place; when most of a frame's markers disagree with the
  // state, either the state is off by more than its covariance says (an impact the IMU's rate
  // missed: inflated, the frame then corrects it) or the frame is wrong as a whole (a clock
  // glitch, a knock; gated: fusing the few that pass one after the other would pull the state
  // and its biases towards it).
  int usable = 0;
  double capped_nis_sum = 0.0;
  bool frame_outside = MostMarkersOutsideTheGate(frame, a, &usable, &capped_nis_sum);
  // A bank member's weight comes from the frame's likelihood under its prediction: the update
  // below computes it on the way unless the frame is outside (inflated, or not fused at all).
  const bool likelihood_in_update = !frame_outside;
  if (in_bank_ && !likelihood_in_update) last_log_likelihood_ = FrameLogLikelihood(frame, a);
  double log_likelihood = 0.0;
  outside_frames_in_a_row_ = frame_outside ? outside_frames_in_a_row_ + 1 : 0;
  // Fewer than 3 usable markers cannot restart the filter; they neither count nor reset.
  const bool counts_towards_restart = usable >= 3 && options_.reacquire_after_frames > 0;
  const bool restarts_if_gated =
      counts_towards_restart && gated_frames_in_a_row_ + 1 >= options_.reacquire_after_frames;
  // The frame that would restart the filter does so rather than inflate (see below). One or two
  // markers cannot outvote a reflection, which seldom lasts two frames; a state that is off
  // stays off, so they inflate from the second frame outside the gate.
  const bool may_inflate = usable >= 3 ? !restarts_if_gated : outside_frames_in_a_row_ >= 2;
  if (frame_outside && may_inflate && InflateUntilMostMarkersPass(frame, usable, &a)) {
    frame_outside = false;
    ++counters_.frames_inflated;
  }
  // Gated as a whole only with 3 or more; otherwise one by one.
  frame_outside = frame_outside && usable >= 3;
  std::array<int, OtsFrame::kMaxMarkers> fused;
  for (int m = 0; m < frame.num_markers; ++m) {
    const MarkerObservation& o = frame.markers[m];
    if (!IsUsableMarker(o, static_cast<int>(U_markers_.size()), options_.ots.quality_min)) {
      ++counters_.markers_dropped;
      continue;
    }
    const MarkerInnovation in = frame_outside ? MarkerInnovation() : Innovate(a, o);
    if (!frame_outside) log_likelihood += MarkerLogLikelihood(in, options_.gate_chi2);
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
    fused[used] = m;
    ++used;
    ++counters_.markers_used;
  }
  if (in_bank_ && likelihood_in_update) last_log_likelihood_ = log_likelihood;
  // A frame gated as a whole says the frame is wrong, not the motion model: it moves the noise
  // scales no more than it moves the state. The new scales drive the re-propagation from here.
  if (!frame_outside && options_.process_noise.enabled()) {
    std::array<MarkerObservation, OtsFrame::kMaxMarkers> fused_markers;
    for (int i = 0; i < used; ++i) fused_markers[i] = frame.markers[fused[i]];
    noise_scale_.AddFrame(
        t_phys, capped_nis_sum, 3 * usable,
        RigidFitResidual(options_.target, fused_markers.data(), used, options_.ots.quality_min,
                         noise_, noise_scale_.marker_noise_scale_lateral(),
                         noise_scale_.marker_noise_scale_along()));
    ScaleProcessNoise();
  }
  if (used == 0) {
    if (counts_towards_restart) ++gated_frames_in_a_row_;
    if (restarts_if_gated) {
      const PointSetFitResult fit = FitPointSet(options_.target, frame.markers.data(),
                                                frame.num_markers, options_.ots.quality_min);
      if (fit.ok) {
        StartFrom(fit.W_T_body, &a);
        gated_frames_in_a_row_ = 0;
        outside_frames_in_a_row_ = 0;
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
  last_log_likelihood_ = std::nan("");
  if (!std::isfinite(frame.t_rx_s) || frame.num_markers < 0 ||
      frame.num_markers > OtsFrame::kMaxMarkers) {
    return FrameResult::kNotFinite;
  }
  double t_phys = options_.ots.CaptureTime(frame.t_rx_s);
  // A frame within a nanosecond of a buffered entry is fused at that entry: no near-empty
  // interval, and the same result whichever side of it rounding puts the frame.
  const int k = buffer_.FindIndex(t_phys);
  if (k + 1 < buffer_.size() && buffer_.At(k + 1).t_s - t_phys < 1e-9) {
    t_phys = buffer_.At(k + 1).t_s;
  } else if (k >= 0 && t_phys - buffer_.At(k).t_s < 1e-9) {
    t_phys = buffer_.At(k).t_s;
  }
  if (!(t_phys <= time_s())) {  // also before the first IMU sample
    if (pending_.size() == pending_.capacity()) {
      pending_.erase(pending_.begin());
      ++counters_.frames_pending_dropped;
    }
    pending_.push_back(frame);
    return FrameResult::kPending;
  }
  if (!bank_.empty()) return BankAddOtsFrame(frame);
  if (t_phys < buffer_.At(0).t_s) {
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
