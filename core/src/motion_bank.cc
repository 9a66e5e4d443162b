// The OTS/IMU EKF's bank of motion priors (OtsImuEkfOptions::motion_bank): multiple-model
// adaptive estimation (Magill 1965; Bar-Shalom, Li, Kirubarajan 2001, 11.6) with a Markov
// switching probability that keeps every prior in play. Each member is a whole filter with its
// own delayed-state buffer, so a delayed frame is fused at its physical time by every member.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

using ekf::kA, ekf::kBa, ekf::kBw, ekf::kJ, ekf::kP, ekf::kTh, ekf::kV;

OtsImuEkfOptions WithPrior(OtsImuEkfOptions o, const MotionPrior& prior) {
  o.motion_bank.clear();
  o.acceleration_model = prior.model;
  if (prior.model == AccelerationModel::kStateWithJerkPrior) o.jerk_density = prior.density;
  if (prior.model == AccelerationModel::kStateWithSnapPrior) o.snap_density = prior.density;
  return o;
}

// What the output member did with a frame, added to the bank's counters (the IMU's are the
// bank's own).
void AddFrameCounters(const OtsImuEkfCounters& after, const OtsImuEkfCounters& before,
                      OtsImuEkfCounters* sum) {
  sum->frames_fused += after.frames_fused - before.frames_fused;
  sum->frames_too_old += after.frames_too_old - before.frames_too_old;
  sum->frames_out_of_order += after.frames_out_of_order - before.frames_out_of_order;
  sum->frames_pending_dropped += after.frames_pending_dropped - before.frames_pending_dropped;
  sum->frames_without_markers += after.frames_without_markers - before.frames_without_markers;
  sum->markers_used += after.markers_used - before.markers_used;
  sum->markers_dropped += after.markers_dropped - before.markers_dropped;
  sum->markers_gated += after.markers_gated - before.markers_gated;
  sum->reacquisitions += after.reacquisitions - before.reacquisitions;
  sum->frames_inflated += after.frames_inflated - before.frames_inflated;
}

int Heaviest(const double* w, int n) { return static_cast<int>(std::max_element(w, w + n) - w); }

// The weights of the bank's output: its weights, or all on the first prior while coasting.
std::array<double, kMaxMotionBank> OutputWeights(const std::vector<double>& w, bool coasting) {
  std::array<double, kMaxMotionBank> out{};
  for (size_t k = 0; k < w.size(); ++k) out[k] = coasting ? (k == 0 ? 1.0 : 0.0) : w[k];
  return out;
}

// One frame's Bayes step: predicted through the switching (stay with 1 - p, else any prior
// alike), then weighed by the likelihoods.
void Weigh(const double* log_likelihood, double switch_probability, std::vector<double>* w) {
  const int n = static_cast<int>(w->size());
  const double max_log_likelihood = *std::max_element(log_likelihood, log_likelihood + n);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    (*w)[k] = ((1.0 - switch_probability) * (*w)[k] + switch_probability / n) *
              std::exp(log_likelihood[k] - max_log_likelihood);
    sum += (*w)[k];
  }
  for (double& wk : *w) wk /= sum;
}

}  // namespace

OtsImuEkf::OtsImuEkf(const OtsImuEkfOptions& options, const MotionPrior& prior)
    : OtsImuEkf(WithPrior(options, prior)) {
  in_bank_ = true;
}

double OtsImuEkf::MarkerLogLikelihood(const MarkerInnovation& in, double gate_chi2) {
  // log det S = -log det S^-1.
  return -0.5 * (std::min(in.nis, gate_chi2) - std::log(in.S_inv.determinant()));
}

double OtsImuEkf::FrameLogLikelihood(const OtsFrame& frame, const Entry& prior) const {
  Entry e = prior;
  double log_likelihood = 0.0;
  for (int m = 0; m < frame.num_markers; ++m) {
    const MarkerObservation& o = frame.markers[m];
    if (!IsUsableMarker(o, static_cast<int>(U_markers_.size()), options_.ots.quality_min)) continue;
    const MarkerInnovation in = Innovate(e, o);
    log_likelihood += MarkerLogLikelihood(in, options_.gate_chi2);
    if (!(in.nis <= options_.gate_chi2)) continue;
    const Eigen::Matrix<double, 21, 3> K = in.PHt * in.S_inv;
    e.x = BoxPlus(e.x, K * in.r);
    e.P.noalias() -= K.lazyProduct(in.PHt.transpose());
  }
  return log_likelihood;
}

bool OtsImuEkf::BankAddImu(const ImuSample& s) {
  // Every member sees the same samples and takes or rejects each alike.
  bool taken = false;
  for (OtsImuEkf& member : bank_) taken = member.AddImu(s);
  if (!taken) {
    ++counters_.imu_rejected;
    return false;
  }
  ++counters_.imu_samples;
  Mix();
  ProcessPending();
  return true;
}

FrameResult OtsImuEkf::BankAddOtsFrame(const OtsFrame& frame) {
  const int n = static_cast<int>(bank_.size());
  std::array<OtsImuEkfCounters, kMaxMotionBank> before;
  std::array<FrameResult, kMaxMotionBank> result;
  std::array<double, kMaxMotionBank> log_likelihood;
  bool weighed = true;
  for (int k = 0; k < n; ++k) {
    before[k] = bank_[k].counters();
    result[k] = bank_[k].AddOtsFrame(frame);
    log_likelihood[k] = bank_[k].last_log_likelihood_;
    weighed = weighed && std::isfinite(log_likelihood[k]);
  }
  if (weighed) Weigh(log_likelihood.data(), options_.bank_switch_probability, &bank_weights_);
  const int out = Heaviest(bank_weights_.data(), n);
  const OtsImuEkf& member = bank_[out];
  AddFrameCounters(member.counters(), before[out], &counters_);
  last_nis_ = member.last_nis_;
  last_nis_dof_ = member.last_nis_dof_;
  last_fused_t_ = member.last_fused_t_;
  initialised_ = member.initialised_;
  Mix();
  return result[out];
}

bool OtsImuEkf::BankCoasting() const {
  return options_.bank_coast_after_s > 0.0 &&
         bank_.front().Newest().t_s - last_fused_t_ > options_.bank_coast_after_s;
}

void OtsImuEkf::Mix() {
  const int n = static_cast<int>(bank_.size());
  mixed_weights_ = OutputWeights(bank_weights_, BankCoasting());
  const std::array<double, kMaxMotionBank>& w = mixed_weights_;
  const OtsImuEkf& heaviest = bank_[Heaviest(w.data(), n)];
  const Entry& newest = heaviest.Newest();
  mixed_.t_s = newest.t_s;
  mixed_.imu_sample = newest.imu_sample;
  mixed_.U_w = newest.U_w;
  mixed_.U_a = newest.U_a;
  if (!initialised_) {
    mixed_.x = newest.x;
    mixed_.P = newest.P;
    mixed_covariance_stale_ = false;
    return;
  }
  // The mixture's mean and covariance (moment matching), the orientations averaged in the
  // tangent space of the heaviest member's: P = sum_k w_k (P_k + d_k d_k^T).
  const Eigen::Matrix3d R_ref = newest.x.W_q_U.toRotationMatrix();
  Vector21d mean = Vector21d::Zero();
  for (int k = 0; k < n; ++k) {
    const EkfState& x = bank_[k].Newest().x;
    mixed_dx_[k] << x.W_p_U, LogSo3(R_ref.transpose() * x.W_q_U.toRotationMatrix()), x.W_v_U,
        x.U_b_a, x.U_b_w, x.W_a_U, x.W_j_U;
    mean += w[k] * mixed_dx_[k];
  }
  EkfState& x = mixed_.x;
  x.W_p_U = mean.segment<3>(kP);
  x.W_q_U = Eigen::Quaterniond(R_ref * ExpSo3(mean.segment<3>(kTh))).normalized();
  x.W_v_U = mean.segment<3>(kV);
  x.U_b_a = mean.segment<3>(kBa);
  x.U_b_w = mean.segment<3>(kBw);
  x.W_a_U = mean.segment<3>(kA);
  x.W_j_U = mean.segment<3>(kJ);
  for (int k = 0; k < n; ++k) mixed_dx_[k] -= mean;
  mixed_covariance_stale_ = true;
}

void OtsImuEkf::MixCovariance() const {
  mixed_.P.setZero();
  for (size_t k = 0; k < bank_.size(); ++k) {
    const Vector21d& d = mixed_dx_[k];
    mixed_.P += mixed_weights_[k] * (bank_[k].Newest().P + d * d.transpose());
  }
  mixed_covariance_stale_ = false;
}

}  // namespace mocomp
