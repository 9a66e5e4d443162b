#ifndef MOCOMP_CORE_PROCESS_NOISE_SCALE_H_
#define MOCOMP_CORE_PROCESS_NOISE_SCALE_H_

#include <cmath>
#include <string>

namespace mocomp {

// Covariance matching of the process noise (Mehra 1972; Akhlaghi et al. 2017): a filter whose
// markers come out further from its predictions than its covariance says (NIS per degree of
// freedom above 1) is driven by more motion than its noise densities allow, so they are scaled
// up until the innovations match their covariance again, and back down to the configured
// densities when they do. With the IMU as the prediction's input the scale moves the gains
// only, never the prediction through a gap, which the IMU alone makes.
struct ProcessNoiseScaleOptions {
  // How fast the scale follows the innovations (s); 0 (the default) turns the adaptation off.
  // 0.05 with the deadband below is the best setting measured on DIODEM segments 1-5 and the
  // simulated tracking, breathing and fast scenarios (docs/tracking.md: why it is not the
  // default).
  double time_constant_s = 0.0;
  // The largest factor on the process-noise covariance (the densities take its square root).
  double max_scale = 100.0;
  // A NIS per degree of freedom between 1 and 1 + nis_deadband moves nothing: the scale rises
  // only on innovations clearly beyond their covariance (one frame of 4 markers scatters by
  // 0.4 about 1), so that a filter whose model fits is left as it is.
  double nis_deadband = 0.5;
  bool IsValid(std::string* why) const;
};

class ProcessNoiseScale {
 public:
  explicit ProcessNoiseScale(const ProcessNoiseScaleOptions& options = {});

  // One frame at t_s (its physical time, s): the sum over its usable markers of their NIS, each
  // capped at the gate (a reflection weighs no more than a marker at the gate), and their
  // degrees of freedom (3 per marker). The first frame, frames without markers and frames not
  // after the one before change nothing.
  void AddFrame(double t_s, double capped_nis_sum, int dof);
  // The factor on the process noise's covariance, in [1, max_scale].
  double scale() const { return scale_; }

 private:
  ProcessNoiseScaleOptions options_;
  double scale_ = 1.0;
  double last_t_s_ = std::nan("");
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_PROCESS_NOISE_SCALE_H_
