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

namespace {

// The drive of an integrator on the log of a scale: the excess of a ratio over 1 + deadband, or
// its shortfall under 1.
double Drive(double ratio, double deadband) {
  if (ratio > 1.0 + deadband) return ratio - 1.0 - deadband;
  if (ratio < 1.0) return ratio - 1.0;
  return 0.0;
}

}  // namespace

void ProcessNoiseScale::AddFrame(double t_s, double capped_nis_sum, int dof,
                                 const MarkerFitResidual& fit) {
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
  // The NIS per degree of freedom scatters by sqrt(2 / dof) about 1: a frame of one marker
  // (3 dof) twice as much as one of four, so its deadband is twice as wide.
  const double deadband = options_.nis_deadband * std::sqrt(12.0 / dof);
  scale_ = std::clamp(std::exp(std::log(scale_) + gain * Drive(nis_per_dof, deadband)), 1.0,
                      options_.max_scale);
  const double slow_gain = std::min(1.0, dt_s / (kMarkerNoiseSlowdown * options_.time_constant_s));
  const double chi2[2] = {fit.chi2_lateral, fit.chi2_along};
  const double fit_dof[2] = {fit.dof_lateral, fit.dof_along};
  for (int d = 0; d < 2; ++d) {
    if (!(fit_dof[d] > 0.0) || !std::isfinite(chi2[d]) || !(chi2[d] >= 0.0)) continue;
    // The ratio is of the residual under the factor now: the factor times it is this frame's
    // estimate of the noise's variance over the configured one, and the factor their running
    // mean. No deadband: averaged over ten time constants the scatter is small, and a band
    // would leave the markers' noise short of its level by as much.
    const double marker_gain = std::max(slow_gain, 1.0 / ++marker_fits_[d]);
    double& s = marker_noise_scale_[d];
    s = std::clamp(s + marker_gain * (s * chi2[d] / fit_dof[d] - s), 1.0, options_.max_scale);
    marker_fits_[d] = std::min(marker_fits_[d], 1 << 20);
  }
}

}  // namespace mocomp
