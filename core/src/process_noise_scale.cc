#include "mocomp/core/process_noise_scale.h"

#include <algorithm>
#include <cmath>

namespace mocomp {

bool ProcessNoiseScaleOptions::IsValid(std::string* why) const {
  if (!(time_constant_s >= 0.0) || !std::isfinite(time_constant_s)) {
    *why = "time_constant_s must be >= 0 and finite";
    return false;
  }
  if (!(max_scale >= 1.0) || !std::isfinite(max_scale)) {
    *why = "max_scale must be >= 1 and finite";
    return false;
  }
  if (!(nis_deadband >= 0.0) || !std::isfinite(nis_deadband)) {
    *why = "nis_deadband must be >= 0 and finite";
    return false;
  }
  return true;
}

ProcessNoiseScale::ProcessNoiseScale(const ProcessNoiseScaleOptions& options) : options_(options) {}

void ProcessNoiseScale::AddFrame(double t_s, double capped_nis_sum, int dof) {
  if (!(options_.time_constant_s > 0.0) || dof <= 0 || !std::isfinite(capped_nis_sum) ||
      !std::isfinite(t_s)) {
    return;
  }
  if (std::isnan(last_t_s_)) {
    last_t_s_ = t_s;
    return;
  }
  if (!(t_s > last_t_s_)) return;
  const double dt_s = t_s - last_t_s_;
  last_t_s_ = t_s;
  // Integral action on log(scale), up while the NIS per degree of freedom exceeds 1 + deadband,
  // down while it is below 1. One frame after a long gap moves it no more than one time
  // constant's worth.
  const double gain = std::min(1.0, dt_s / options_.time_constant_s);
  const double nis_per_dof = capped_nis_sum / dof;
  double drive = 0.0;
  if (nis_per_dof > 1.0 + options_.nis_deadband) {
    drive = nis_per_dof - 1.0 - options_.nis_deadband;
  } else if (nis_per_dof < 1.0) {
    drive = nis_per_dof - 1.0;
  }
  const double log_scale = std::log(scale_) + gain * drive;
  scale_ = std::clamp(std::exp(log_scale), 1.0, options_.max_scale);
}

}  // namespace mocomp
