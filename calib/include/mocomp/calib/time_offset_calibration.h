#ifndef MOCOMP_CALIB_TIME_OFFSET_CALIBRATION_H_
#define MOCOMP_CALIB_TIME_OFFSET_CALIBRATION_H_

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mocomp/calib/pose_pair_calibration.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::calib {

struct TimeOffsetOptions {
  // The correlation of the two streams' angular speeds searches offsets up to this (s).
  double search_s = 1.0;
  double grid_hz = 200.0;  // both speeds are resampled on this grid for the correlation
  // The angular speed is the rotation over this window (s) divided by it: a derivative that
  // the streams' noise does not swamp.
  double speed_window_s = 0.1;
  // Pose pairs are taken along stream A at least this far apart (s; 0: every sample). Keep
  // the pairs' positions between B's samples spread: interpolating a noisy stream averages its
  // noise most half-way between samples, and pairs that all sit at one phase (a spacing that is
  // a multiple of both sample periods) pull the offset towards that phase.
  double pair_spacing_s = 0.0;
  // The refinement minimises the AX = ZB cost over the offset within this of the correlation
  // peak (s), to this tolerance (s).
  double refine_window_s = 0.03;
  double tolerance_s = 1e-4;
  // The offset is also refined on each of this many disjoint time windows of the pairs, and
  // their spread gives a second sigma (TimeOffsetSummary::sigma_offset_windows_s); 0: not.
  int windows = 10;
  // A block bootstrap of the offset: this many replicates (0: none), each refined on `windows`
  // windows of the pairs drawn with replacement (the same disjoint windows as above; seeded).
  // Each costs one refinement (on ETH's 1687 pairs about 2 s), hence off by default.
  int bootstrap_replicates = 0;
  uint64_t bootstrap_seed = 1;
  PosePairOptions solver;
  // Weights of the pose-pair residuals: re-estimated from the residuals of a first solve at the
  // correlation peak, so that the outlier test and the offset's sigma use the data's own scale.
  double sigma_m = 1e-3;
  double sigma_rad = 1e-3;

  bool IsValid(std::string* why) const;
};

struct TimeOffsetSummary {
  double correlation_offset_s = 0.0;  // where the two angular-speed profiles match best
  double correlation_peak = 0.0;      // their correlation coefficient there (1: identical)
  double offset_s = 0.0;              // refined: the minimum of the AX = ZB cost
  double sigma_offset_s = 0.0;        // 1 sigma, from the cost's curvature at the minimum
  // 1 sigma over time windows (batch means): the offsets refined on `windows` disjoint windows
  // of the pairs, their standard deviation / sqrt(windows). The curvature's sigma takes every
  // pair as independent; consecutive pairs of a stream share their motion and the errors of the
  // samples between them, which this one sees. NaN when not computed.
  double sigma_offset_windows_s = std::nan("");
  std::vector<double> window_offsets_s;
  // With bootstrap_replicates: the standard deviation of the replicates' offsets (NaN when not
  // computed) and the replicates themselves.
  double sigma_offset_bootstrap_s = std::nan("");
  std::vector<double> bootstrap_offsets_s;
  PosePairSummary calibration;     // X, Z at offset_s
  PosePairSummary without_offset;  // X, Z with the streams taken as synchronised
  int num_pairs = 0;
  double sigma_m = 0.0, sigma_rad = 0.0;  // the re-estimated weights (per axis)

  // The calibration's keys at offset_s, then the offset's (s). Written, not read.
  template <class Archive>
  void Serialize(Archive* a) {
    calibration.Serialize(a);
    a->Visit("time_offset_s", &offset_s);
    a->Visit("sigma_time_offset_s", &sigma_offset_s);
    // The same over disjoint time windows (consecutive pairs are not independent).
    a->Visit("sigma_time_offset_windows_s", &sigma_offset_windows_s);
    a->Visit("window_time_offsets_s", &window_offsets_s);
    if (!bootstrap_offsets_s.empty()) {
      a->Visit("sigma_time_offset_bootstrap_s", &sigma_offset_bootstrap_s);
      a->Visit("bootstrap_time_offsets_s", &bootstrap_offsets_s);
    }
    a->Visit("time_offset_from_speeds_s", &correlation_offset_s);
    a->Visit("without_offset_residual_rms_mm", &without_offset.rms_translation_m, kMmPerM);
  }
};

// Hand-eye calibration of two unsynchronised pose streams: A_i X = Z B(t_i + offset), with
// B interpolated on SE(3) at the shifted times of A's samples. The offset starts where the
// streams' angular-speed profiles match best (they do not depend on X and Z: both streams see
// the same rigid rotation) and is refined on the AX = ZB cost; X and Z come from SolveAxZb.
// Throws std::invalid_argument when a stream has fewer than 10 poses, times that do not
// increase, or when the streams do not overlap.
TimeOffsetSummary SolveAxZbWithTimeOffset(const std::vector<StampedPose>& A,
                                          const std::vector<StampedPose>& B,
                                          const TimeOffsetOptions& options = {});

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_TIME_OFFSET_CALIBRATION_H_
