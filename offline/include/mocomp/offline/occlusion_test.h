#ifndef MOCOMP_OFFLINE_OCCLUSION_TEST_H_
#define MOCOMP_OFFLINE_OCCLUSION_TEST_H_

#include <cstdint>
#include <string>
#include <vector>

#include "mocomp/core/fields.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/offline/tracking_replay.h"

namespace mocomp {

// The occlusion test of a real recording (no truth needed): the estimator is run with markers
// hidden in windows of window_s, one window every period_s, once per phase (the windows start
// 0, 1, 2, ... s into each period), so that every second of the recording starts one window.
// The markers it was not given are predicted from its estimate at their frames' physical times
// and compared with where the OTS saw them; the baseline holds the last pose the OTS alone saw
// before the window (the point-set fit of the last frame with 3 or more markers).
struct OcclusionTestOptions {
  enum class Kind {
    kBlackout,      // every marker hidden
    kSingleMarker,  // all but one (the first usable one of each frame) hidden
  };
  Kind kind = Kind::kBlackout;
  double window_s = 0.2;
  double period_s = 5.0;
  double startup_s = 2.0;  // no window before this much of the estimate
  bool IsValid(std::string* why) const;
};

struct OcclusionWindowScore {
  double start_s = 0.0, end_s = 0.0;  // physical time of the session
  int64_t n = 0;                      // hidden markers scored
  double rms_m = 0.0, max_m = 0.0;
  double hold_rms_m = 0.0, hold_max_m = 0.0;  // holding the last pose

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("start_s", &start_s);
    a->Visit("end_s", &end_s);
    a->Visit("n", &n);
    a->Visit("rms_mm", &rms_m, kMmPerM);
    a->Visit("max_mm", &max_m, kMmPerM);
    a->Visit("hold_rms_mm", &hold_rms_m, kMmPerM);
    a->Visit("hold_max_mm", &hold_max_m, kMmPerM);
  }
};

struct OcclusionTestScore {
  std::vector<OcclusionWindowScore> windows;  // with at least one scored marker, by start
  int64_t n = 0;
  double rms_m = 0.0, max_m = 0.0, hold_rms_m = 0.0, hold_max_m = 0.0;  // over all windows

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("n", &n);
    a->Visit("rms_mm", &rms_m, kMmPerM);
    a->Visit("max_mm", &max_m, kMmPerM);
    a->Visit("hold_rms_mm", &hold_rms_m, kMmPerM);
    a->Visit("hold_max_mm", &hold_max_m, kMmPerM);
    a->Visit("windows", &windows);
  }
};

// Throws std::invalid_argument for invalid options, when the estimator never starts, or when
// no window holds a marker to score.
OcclusionTestScore ScoreByOcclusionWindows(const TrackingSession& session, TrackingMode mode,
                                           const OcclusionTestOptions& options);

}  // namespace mocomp

#endif  // MOCOMP_OFFLINE_OCCLUSION_TEST_H_
