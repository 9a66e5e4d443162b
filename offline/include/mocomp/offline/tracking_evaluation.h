#ifndef MOCOMP_OFFLINE_TRACKING_EVALUATION_H_
#define MOCOMP_OFFLINE_TRACKING_EVALUATION_H_

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mocomp/core/fields.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/offline/tracking_replay.h"

namespace mocomp {

// The p-quantile of the chi-square distribution with dof degrees of freedom, by the
// Wilson-Hilferty approximation (relative error below 1 % for dof >= 3 at the 2.5 and 97.5 %
// points used here).
double ChiSquareQuantile(double p, int dof);

struct PoseErrorStats {
  int64_t n = 0;
  double rms_m = 0.0, max_m = 0.0;
  double rms_rad = 0.0, max_rad = 0.0;
  // The position error along the line of sight from the centre of the session's cameras and
  // across it (RMS per axis of the other two): a stereo tracker is worst in depth, and this
  // says how much of the error is its. NaN without camera centres.
  double rms_along_m = std::numeric_limits<double>::quiet_NaN();
  double rms_across_m = std::numeric_limits<double>::quiet_NaN();

  // As evaluation.json and Python show it: mm and degrees.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rms_mm", &rms_m, kMmPerM);
    a->Visit("rms_along_mm", &rms_along_m, kMmPerM);
    a->Visit("rms_across_mm", &rms_across_m, kMmPerM);
    a->Visit("max_mm", &max_m, kMmPerM);
    a->Visit("rms_deg", &rms_rad, kDegPerRad);
    a->Visit("max_deg", &max_rad, kDegPerRad);
    a->Visit("samples", &n);
  }
};

struct TrackingEvaluationOptions {
  double startup_s = 2.0;  // ignored at the start of the run
  double recovery_threshold_m = 0.2e-3;
  // Samples this long after a total blackout are kept out of the 3+ and 1-2 statistics: they
  // are the recovery, judged by recovery_s.
  double recovery_window_s = 0.2;
  // Truth samples further apart than this are a gap (the reference lost the target): the
  // estimate is not scored there rather than against an interpolated truth.
  double truth_max_gap_s = 0.05;
};

// Errors of an estimate against the session's truth, split by what the estimator has seen (the
// markers of the newest frame received), and the filter's consistency.
struct TrackingEvaluation {
  PoseErrorStats outside_blackout;  // after start-up, every sample not in a total blackout
  PoseErrorStats three_plus;        // 3 or more markers seen
  PoseErrorStats one_two;           // 1 or 2 markers seen
  PoseErrorStats one, two;          // of one_two: exactly 1, exactly 2 markers seen
  PoseErrorStats blackout;          // no marker seen
  PoseErrorStats after_blackout;    // within recovery_window_s after a blackout
  // Largest |error_i| / (3 sigma_i) over the blackout samples, per position axis (<= 1: inside
  // the filter's own 3-sigma bound). NaN without covariance or blackout.
  double blackout_sigma_ratio = 0.0;
  // Time after each blackout until the position error is first back below the threshold (the
  // worst over the blackouts; NaN if it never is).
  double recovery_s = 0.0;
  // Time shift (s) of the estimate that fits the truth best while 3+ markers are seen (within
  // +-0.1 s): the remaining lag.
  double lag_s = 0.0;
  // Fraction of samples whose NEES (6-dof pose of U) / frames whose NIS lie inside the 95 %
  // two-sided chi-square bounds.
  double nees_in_bounds = 0.0;
  double nis_in_bounds = 0.0;
  double nees_mean = 0.0;         // expected 6
  double nis_mean_per_dof = 0.0;  // expected 1

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("outside_blackout", &outside_blackout);
    a->Visit("three_plus", &three_plus);
    a->Visit("one_two", &one_two);
    a->Visit("two", &two);
    a->Visit("one", &one);
    a->Visit("blackout", &blackout);
    a->Visit("after_blackout", &after_blackout);
    a->Visit("blackout_sigma_ratio", &blackout_sigma_ratio);
    a->Visit("recovery_s", &recovery_s);
    a->Visit("lag_ms", &lag_s, kMsPerS);
    a->Visit("nees_in_bounds", &nees_in_bounds);
    a->Visit("nis_in_bounds", &nis_in_bounds);
    a->Visit("nees_mean", &nees_mean);
    a->Visit("nis_mean_per_dof", &nis_mean_per_dof);
  }
};

// Throws std::invalid_argument when the session has no truth or the estimate is empty.
TrackingEvaluation EvaluateTracking(const TrackingSession& session, const TrackingEstimate& est,
                                    const TrackingEvaluationOptions& options = {});

// Scoring without truth (real data): markers the estimator was not given are predicted from its
// estimate and compared with what the OTS saw. In every hide_every-th frame with 2 or more
// markers one marker (in turn) is hidden; every drop_every-th frame (0: none) is dropped whole.
struct HiddenMarkerOptions {
  int hide_every = 5;
  int drop_every = 0;
  double startup_s = 2.0;
  bool IsValid(std::string* why) const;
};

struct HiddenMarkerScore {
  // Distances (m) between the predicted and the seen positions of the hidden markers (they
  // include the OTS's own noise), and of the markers of the dropped frames.
  int64_t hidden_n = 0, dropped_n = 0;
  double hidden_rms_m = 0.0, hidden_max_m = 0.0;
  double dropped_rms_m = 0.0, dropped_max_m = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("hidden_rms_mm", &hidden_rms_m, kMmPerM);
    a->Visit("hidden_max_mm", &hidden_max_m, kMmPerM);
    a->Visit("hidden_n", &hidden_n);
    a->Visit("dropped_rms_mm", &dropped_rms_m, kMmPerM);
    a->Visit("dropped_max_mm", &dropped_max_m, kMmPerM);
    a->Visit("dropped_n", &dropped_n);
  }
};

// Runs the estimator (kTight or kLoose; kOtsOnly predicts with the last pose) on the session
// with markers hidden and scores its predictions at the frames' physical times. Throws
// std::invalid_argument for invalid options or when nothing could be scored.
HiddenMarkerScore ScoreByHiddenMarkers(const TrackingSession& session, TrackingMode mode,
                                       const HiddenMarkerOptions& options = {});

}  // namespace mocomp

#endif  // MOCOMP_OFFLINE_TRACKING_EVALUATION_H_
