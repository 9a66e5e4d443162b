#include "mocomp/core/adaptive_velocity_filter.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp {

bool AdaptiveVelocityFilterOptions::IsValid(std::string* why) const {
  for (int i = 0; i < kNumObservers; ++i) {
    if (!(bandwidths_hz[i] > 0.0) || (i > 0 && !(bandwidths_hz[i] > bandwidths_hz[i - 1]))) {
      if (why) *why = "bandwidths_hz must be positive and increasing";
      return false;
    }
  }
  if (!(score_period_s > 0.0 && score_horizon_s >= score_period_s &&
        score_horizon_s / score_period_s < 126.0)) {
    if (why) *why = "score_period_s must be positive, score_horizon_s 1 to 125 score periods";
    return false;
  }
  if (!(score_rise_time_constant_s > 0.0 && score_fall_time_constant_s > 0.0 &&
        blend_time_constant_s > 0.0)) {
    if (why) *why = "the time constants must be positive";
    return false;
  }
  return true;
}

AdaptiveVelocityFilter::AdaptiveVelocityFilter(const AdaptiveVelocityFilterOptions& options)
    : options_(options) {
  ThrowUnlessValid(options_, "AdaptiveVelocityFilterOptions");
  for (int i = 0; i < kN; ++i) w_radps_[i] = 2.0 * M_PI * options_.bandwidths_hz[i];
  score_rise_ = 1.0 - std::exp(-options_.score_period_s / options_.score_rise_time_constant_s);
  score_fall_ = 1.0 - std::exp(-options_.score_period_s / options_.score_fall_time_constant_s);
  Reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

void AdaptiveVelocityFilter::Reset(const Eigen::Vector3d& W_p, const Eigen::Vector3d& W_v) {
  for (Observer& o : observers_) o = {W_p, W_v, Eigen::Vector3d::Zero()};
  score_.fill(0.0);
  weight_.fill(0.0);
  weight_[kN] = 1.0;
  pending_begin_ = pending_size_ = 0;
  t_s_ = 0.0;
  next_prediction_s_ = 0.0;
  scored_ = false;
  v_ = W_v;
}

void AdaptiveVelocityFilter::ScoreDuePredictions(const Eigen::Vector3d& W_p_m) {
  while (pending_size_ > 0 && pending_[pending_begin_].due_s <= t_s_) {
    const Pending& due = pending_[pending_begin_];
    for (int i = 0; i < kC; ++i) {
      const double e2 = (due.W_p[i] - W_p_m).squaredNorm();
      if (!scored_) {
        score_[i] = e2;
      } else {
        score_[i] += (e2 > score_[i] ? score_rise_ : score_fall_) * (e2 - score_[i]);
      }
    }
    scored_ = true;
    pending_begin_ = (pending_begin_ + 1) % kMaxPending;
    --pending_size_;
  }
}

void AdaptiveVelocityFilter::Predict(const Eigen::Vector3d& W_p_m, const Eigen::Vector3d& W_v_m) {
  if (t_s_ < next_prediction_s_ || pending_size_ == kMaxPending) return;
  next_prediction_s_ = t_s_ + options_.score_period_s;
  const double T = options_.score_horizon_s;
  Pending& p = pending_[(pending_begin_ + pending_size_) % kMaxPending];
  p.due_s = t_s_ + T;
  const Eigen::Vector3d W_p_common = W_p_m + 0.5 * T * T * observers_[kN - 1].a;
  for (int i = 0; i < kC; ++i) p.W_p[i] = W_p_common + T * (i < kN ? observers_[i].v : W_v_m);
  ++pending_size_;
}

const Eigen::Vector3d& AdaptiveVelocityFilter::Step(double dt, const Eigen::Vector3d& W_p_m,
                                                    const Eigen::Vector3d& W_v_m) {
  if (!(dt > 0.0) || !W_p_m.allFinite() || !W_v_m.allFinite()) return v_;
  if (dt > kMaxGap_s) {  // a stalled loop: what the observers knew is stale
    Reset(W_p_m, W_v_m);
    return v_;
  }
  t_s_ += dt;
  // Euler steps short enough for the fastest observer (3 w h < 0.2) whatever dt is.
  const int substeps = static_cast<int>(std::ceil(dt * 3.0 * w_radps_[kN - 1] / 0.2));
  const double h = dt / substeps;
  for (int i = 0; i < kN; ++i) {
    Observer& o = observers_[i];
    const double w = w_radps_[i];
    for (int k = 0; k < substeps; ++k) {
      const Eigen::Vector3d e = W_p_m - o.p;
      o.p += h * (o.v + 3.0 * w * e);
      o.v += h * (o.a + 3.0 * w * w * e);
      o.a += h * (w * w * w * e);
    }
  }
  ScoreDuePredictions(W_p_m);
  Predict(W_p_m, W_v_m);

  if (scored_) {
    const int best =
        static_cast<int>(std::min_element(score_.begin(), score_.end()) - score_.begin());
    const double alpha = 1.0 - std::exp(-dt / options_.blend_time_constant_s);
    for (int i = 0; i < kC; ++i) weight_[i] += alpha * ((i == best ? 1.0 : 0.0) - weight_[i]);
  }
  v_ = weight_[kN] * W_v_m;
  for (int i = 0; i < kN; ++i) v_ += weight_[i] * observers_[i].v;
  return v_;
}

}  // namespace mocomp
