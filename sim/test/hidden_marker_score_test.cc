// ScoreByHiddenMarkers (core) on a simulated session, where the truth tells what the score
// should be.
#include <gtest/gtest.h>

#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp {
namespace {

TEST(HiddenMarkerScore, RanksTheEstimatorsAsTheTruthDoes) {
  sim::TrackingScenario sc = sim::TrackingScenario::Default();
  sc.duration_s = 10.0;
  sc.phases.clear();
  const TrackingSession s = sim::SimulateTrackingSession(sc);
  HiddenMarkerOptions o;
  o.drop_every = 20;
  const HiddenMarkerScore tight = ScoreByHiddenMarkers(s, TrackingMode::kTight, o);
  const HiddenMarkerScore ots = ScoreByHiddenMarkers(s, TrackingMode::kOtsOnly, o);
  const TrackingEvaluation truth = EvaluateTracking(s, ReplayTracking(s, TrackingMode::kTight));
  printf(
      "hidden markers: tight %.3f mm (dropped frames %.3f mm), ots-only %.3f mm; tight against "
      "the truth %.3f mm\n",
      1e3 * tight.hidden_rms_m, 1e3 * tight.dropped_rms_m, 1e3 * ots.hidden_rms_m,
      1e3 * truth.outside_blackout.rms_m);
  EXPECT_GT(tight.hidden_n, 80);   // 8 s after the start-up, one of every 5 frames at 60 Hz: 96
  EXPECT_GT(tight.dropped_n, 80);  // every 20th frame, 4 markers: 96
  // A marker's prediction error is the pose error at its lever arm plus the OTS's noise
  // (0.1 / 0.1 / 0.29 mm): above the error against the truth, and far below the latency
  // uncompensated OTS-only estimate.
  EXPECT_GT(tight.hidden_rms_m, truth.outside_blackout.rms_m);
  EXPECT_LT(tight.hidden_rms_m, 2.0 * truth.outside_blackout.rms_m + 0.3e-3);
  EXPECT_LT(tight.hidden_rms_m, 0.2 * ots.hidden_rms_m);
}

TEST(HiddenMarkerScore, InvalidOptionsAreRejected) {
  HiddenMarkerOptions o;
  o.hide_every = 0;
  EXPECT_THROW(ScoreByHiddenMarkers(TrackingSession{}, TrackingMode::kTight, o),
               std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
