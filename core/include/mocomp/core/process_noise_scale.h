#ifndef MOCOMP_CORE_PROCESS_NOISE_SCALE_H_
#define MOCOMP_CORE_PROCESS_NOISE_SCALE_H_

#include <cmath>
#include <string>

#include "mocomp/core/rigid_fit_residual.h"

namespace mocomp {

// Covariance matching of the process noise (Mehra 1972; Akhlaghi et al. 2017): a filter whose
// markers come out further from its predictions than its covariance says (NIS per degree of
// freedom above 1) is driven by more motion than its noise densities allow, so they are scaled
// up until the innovations match their covariance again, and back down to the configured
// densities when they do. With the IMU as the prediction's input the scale moves the gains
// only, never the prediction through a gap, which the IMU alone makes. A second factor, on the
// markers' noise, comes from each frame's own rigid fit, so that markers noisier than
// configured are not taken for a motion model too stiff; it is two factors, across and along
// the lines of sight, since a tracker's noise can have another shape than configured and one
// factor cannot match both (the motion's factor took up the rest).
struct ProcessNoiseScaleOptions {
  // How fast the scale follows the innovations (s); 0 (the default here, and the simulator's)
  // turns the adaptation off. Recordings get 0.05 (io::RecordingFilterOptions), the setting
  // measured best on DIODEM segments 1-5 and the simulated tracking, breathing and fast
  // scenarios, then checked on EuRoC and BROAD (docs/tracking.md).
  double time_constant_s = 0.0;
  // The largest factor on the process-noise covariance (the densities take its square root),
  // and on the markers' noise covariance.
  double max_scale = 100.0;
  // A NIS per degree of freedom between 1 and 1 + nis_deadband moves nothing: the scale rises
  // only on innovations clearly beyond their covariance (one frame of 4 markers scatters by
  // 0.4 about 1), so that a filter whose model fits is left as it is. The band is that of a
  // frame of 4 markers (12 dof); a frame of d dof gets sqrt(12 / d) times it, as it scatters
  // by sqrt(2 / d).
  double nis_deadband = 0.5;
  bool IsValid(std::string* why) const;
  bool enabled() const { return time_constant_s > 0.0; }
};

class ProcessNoiseScale {
 public:
  explicit ProcessNoiseScale(const ProcessNoiseScaleOptions& options = {});

  // One frame at t_s (its physical time, s): the sum over its usable markers of their NIS, each
  // capped at the gate (a reflection weighs no more than a marker at the gate), and their
  // degrees of freedom (3 per marker). The filter leaves out frames it gates as a whole: a
  // frame that is wrong says nothing about the motion model. The first frame, frames without
  // markers and frames not after the one before change nothing.
  //
  // fit: the frame's own rigid fit to the markers fused (RigidFitResidual). Its expectation is
  // its dof when R is right, whatever the motion model: the NIS alone cannot tell markers
  // noisier than configured from a motion model too stiff, and would take the first for the
  // second.
  void AddFrame(double t_s, double capped_nis_sum, int dof, const MarkerFitResidual& fit = {});
  // The factor on the process noise's covariance, in [1, max_scale].
  double scale() const { return scale_; }
  // The factors on the markers' noise covariance across and along the line of sight, in [1,
  // max_scale]: the running mean of the fits' variance ratios, over the frames seen while they
  // are fewer than kMarkerNoiseSlowdown time constants' worth (the noise configured is a guess,
  // not a measurement), then over kMarkerNoiseSlowdown time constants: kMarkerNoiseSlowdown
  // times slower than scale(), as the markers' noise is the tracker's and changes slowly, the
  // motion's within a frame.
  double marker_noise_scale_lateral() const { return marker_noise_scale_[0]; }
  double marker_noise_scale_along() const { return marker_noise_scale_[1]; }
  static constexpr double kMarkerNoiseSlowdown = 10.0;

 private:
  ProcessNoiseScaleOptions options_;
  double scale_ = 1.0;
  double marker_noise_scale_[2] = {1.0, 1.0};  // lateral, along
  int marker_fits_[2] = {0, 0};
  double last_t_s_ = std::nan("");
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_PROCESS_NOISE_SCALE_H_
