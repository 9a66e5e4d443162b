#include "mocomp/calib/windowed_smoother.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::calib {
namespace {

// 8 s of the default hand-held session: two markers, one marker and a 0.4 s blackout.
TrackingSession ShortSession(uint64_t seed, double duration_s = 8.0) {
  sim::TrackingScenario sc = sim::TrackingScenario::Default();
  sc.duration_s = duration_s;
  sc.phases = {{3.0, 4.5, {0, 1}}, {5.0, 6.0, {2}}, {6.5, 6.9, {}}};
  sc.seed = seed;
  return sim::SimulateTrackingSession(sc);
}

// Solved to a tight tolerance, so that equal problems give equal answers to well below a
// micrometre.
WindowedSmootherOptions Tight(double window_s = std::numeric_limits<double>::infinity()) {
  WindowedSmootherOptions o;
  o.window_s = window_s;
  o.function_tolerance = 1e-12;
  return o;
}

// Largest position difference (m) between two smoother outputs at the states both have.
double LargestDifference_m(const std::vector<SmoothedState>& a, const std::vector<SmoothedState>& b,
                           double from_t_s) {
  double worst = 0.0;
  size_t j = 0;
  for (const SmoothedState& s : a) {
    if (s.t_s < from_t_s) continue;
    while (j < b.size() && b[j].t_s < s.t_s - 1e-9) ++j;
    if (j < b.size() && std::abs(b[j].t_s - s.t_s) < 1e-9) {
      worst = std::max(worst, (b[j].x.W_p_U - s.x.W_p_U).norm());
    }
  }
  return worst;
}

// Feeds a session to a 1 s window; the frame at `bad_frame` (if any) starts from `bad_guess`.
std::vector<SmoothedState> RunWindow(const TrackingSession& session, WindowedSmootherOptions o,
                                     size_t bad_frame, const EkfState* bad_guess,
                                     WindowedSmootherSummary* summary) {
  WindowedSmoother smoother(session.filter, o);
  size_t i = 0;
  for (size_t j = 0; j < session.ots.size(); ++j) {
    while (i < session.imu.size() && session.imu[i].t_s <= session.ots[j].t_rx_s) {
      smoother.AddImu(session.imu[i++]);
    }
    smoother.AddFrame(session.ots[j], j == bad_frame ? bad_guess : nullptr);
  }
  std::vector<SmoothedState> out = smoother.Finish();
  *summary = smoother.summary();
  return out;
}

// One iteration per step (the default) against six: each state is solved again at every frame
// it spends in the window, so it leaves converged. Measured 0.0019 mm apart at most, against
// the smoother's 0.09 mm error.
TEST(WindowedSmoother, OneIterationAStepLeavesTheStatesThatSixDo) {
  const TrackingSession session = ShortSession(8, 6.0);
  WindowedSmootherOptions o;
  o.window_s = 1.0;
  ASSERT_EQ(o.max_iterations_per_step, 1);
  WindowedSmootherSummary one_summary, six_summary;
  const std::vector<SmoothedState> one = RunWindow(session, o, 0, nullptr, &one_summary);
  o.max_iterations_per_step = 6;
  const std::vector<SmoothedState> six = RunWindow(session, o, 0, nullptr, &six_summary);
  ASSERT_EQ(one.size(), six.size());
  const double d = LargestDifference_m(one, six, 0.0);
  printf("1 against 6 iterations a step: %.2g mm apart, %lld against %lld iterations\n", 1e3 * d,
         static_cast<long long>(one_summary.iterations),
         static_cast<long long>(six_summary.iterations));
  EXPECT_LT(d, 0.01e-3);
  EXPECT_LT(one_summary.iterations, six_summary.iterations);
}

// A frame that starts 1 m and 180 degrees away (a wrong guess from outside) is pulled back by
// the steps that follow before its state leaves: its markers may be gated on the way, nothing
// more (measured 0.045 and 0.077 mm from the clean run at the two frames).
TEST(WindowedSmoother, AWrongGuessIsPulledBackBeforeItsStateLeaves) {
  const TrackingSession session = ShortSession(8, 6.0);
  WindowedSmootherOptions o;
  o.window_s = 1.0;
  WindowedSmootherSummary clean_summary, bad_summary;
  const std::vector<SmoothedState> clean = RunWindow(session, o, 0, nullptr, &clean_summary);
  for (size_t frame : {60u, 200u}) {
    EkfState guess = clean[frame].x;
    guess.W_q_U = guess.W_q_U * Eigen::Quaterniond(Eigen::AngleAxisd(
                                    M_PI, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
    guess.W_p_U += Eigen::Vector3d(1.0, -1.0, 0.0);
    guess.W_v_U += Eigen::Vector3d(0.0, 0.0, 10.0);
    const std::vector<SmoothedState> bad = RunWindow(session, o, frame, &guess, &bad_summary);
    ASSERT_EQ(bad.size(), clean.size());
    EXPECT_EQ(bad_summary.failed_solves, 0);
    EXPECT_LT(LargestDifference_m(bad, clean, 0.0), 0.2e-3) << "frame " << frame;
  }
}

TEST(WindowedSmoother, BatchIsMoreAccurateThanTheEkfAndConsistent) {
  const TrackingSession session = ShortSession(1);
  const TrackingEvaluation ekf =
      EvaluateTracking(session, ReplayTracking(session, TrackingMode::kTight));
  const SmootherResult batch = SmoothSession(session);
  const TrackingEvaluation sm = EvaluateTracking(session, batch.estimate);
  // Measured: EKF 0.386 mm / 0.057 deg, batch 0.096 mm / 0.033 deg (NEES mean 5.7). The
  // goals of the smoother (0.12 mm, 0.07 deg) hold on this short run too.
  EXPECT_LT(sm.outside_blackout.rms_m, 0.12e-3);
  EXPECT_LT(sm.outside_blackout.rms_rad, 0.07 * M_PI / 180);
  EXPECT_LT(sm.outside_blackout.rms_m, 0.5 * ekf.outside_blackout.rms_m);
  EXPECT_LT(sm.outside_blackout.rms_rad, ekf.outside_blackout.rms_rad);
  EXPECT_EQ(sm.lag_s, 0.0);
  // Its covariance is right: the 6-dof NEES has a mean near 6 (chi-square, correlated samples).
  EXPECT_GT(sm.nees_mean, 4.0);
  EXPECT_LT(sm.nees_mean, 8.0);
  EXPECT_EQ(batch.summary.failed_solves, 0);
  EXPECT_EQ(batch.summary.marginalized, 0);
}

TEST(WindowedSmoother, MarginalisationKeepsWhatTheLeavingStatesKnew) {
  const TrackingSession session = ShortSession(2, 4.0);
  const SmootherResult batch = SmoothSession(session, Tight());
  // The last window of a 1 s fixed-lag smoother is estimated from everything before it (through
  // the prior) and after it, just as in the batch. Dropping the states instead loses what they
  // knew.
  WindowedSmootherOptions with = Tight(1.0);
  with.solve_every_s = 0.1;
  WindowedSmootherOptions without = with;
  without.marginalize = false;
  const SmootherResult w = SmoothSession(session, with), wo = SmoothSession(session, without);
  EXPECT_GT(w.summary.marginalized, 100);
  const double t_last = batch.states.back().t_s - 1.0;
  const double with_m = LargestDifference_m(w.states, batch.states, t_last);
  const double without_m = LargestDifference_m(wo.states, batch.states, t_last);
  // Measured 8e-6 mm with the prior (the solver's tolerance) and 0.28 mm without.
  printf("last window against the batch: %.2g mm with the prior, %.2g mm without\n", 1e3 * with_m,
         1e3 * without_m);
  EXPECT_LT(with_m, 1e-7);
  EXPECT_GT(without_m, 1e-5);
}

// The covariance a state leaves the window with is the batch's, but for what the second after
// the window knows: never smaller, and close (one second of future holds nearly all of it;
// measured 1.00-1.26 times the batch's trace).
TEST(WindowedSmoother, LeavingStatesCarryTheBatchsCovarianceButForTheFuture) {
  const TrackingSession session = ShortSession(4, 4.0);
  const SmootherResult batch = SmoothSession(session, Tight());
  const SmootherResult w = SmoothSession(session, Tight(1.0));
  ASSERT_EQ(w.states.size(), batch.states.size());
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  size_t compared = 0;
  for (size_t k = 0; k < w.states.size(); ++k, ++compared) {
    if (w.states[k].t_s > batch.states.back().t_s - 1.0) break;  // still in the last window
    const double ratio = w.states[k].P_pose.trace() / batch.states[k].P_pose.trace();
    lowest = std::min(lowest, ratio);
    highest = std::max(highest, ratio);
  }
  printf("window / batch covariance trace over %zu states: %.4f to %.4f\n", compared, lowest,
         highest);
  EXPECT_GT(compared, 150u);  // the 3 s before the last window, at 60 Hz
  EXPECT_GT(lowest, 1.0 - 1e-6);
  EXPECT_LT(highest, 1.5);
}

TEST(WindowedSmoother, WindowCoveringTheSessionEqualsTheBatch) {
  const TrackingSession session = ShortSession(3, 4.0);
  const SmootherResult batch = SmoothSession(session, Tight());
  WindowedSmootherOptions o = Tight(10.0);
  o.solve_every_s = 0.5;
  const SmootherResult w = SmoothSession(session, o);
  ASSERT_EQ(w.states.size(), batch.states.size());
  EXPECT_EQ(w.summary.marginalized, 0);
  // Both end in a solve of the same problem: equal to the solver's tolerance.
  const double d = LargestDifference_m(w.states, batch.states, 0.0);
  printf("window covering the session against the batch: %.2g mm\n", 1e3 * d);
  EXPECT_LT(d, 1e-7);
}

TEST(WindowedSmoother, BadInputIsSkippedAndCounted) {
  TrackingSession session = ShortSession(5, 3.0);
  const SmootherResult clean = SmoothSession(session);
  TrackingSession bad = session;
  ImuSample nan_imu = bad.imu[700];
  nan_imu.U_a.x() = std::numeric_limits<double>::quiet_NaN();
  bad.imu.insert(bad.imu.begin() + 701, nan_imu);       // NaN
  bad.imu.insert(bad.imu.begin() + 900, bad.imu[899]);  // time not increasing
  bad.ots.insert(bad.ots.begin() + 100, bad.ots[100]);  // duplicate frame
  std::swap(bad.ots[120], bad.ots[121]);                // out of order
  bad.ots[130].markers[0].W_p.x() = std::numeric_limits<double>::quiet_NaN();  // NaN marker
  bad.ots[140].num_markers = 0;                                                // nothing seen
  WindowedSmoother smoother(bad.filter, WindowedSmootherOptions{});
  size_t i = 0, j = 0;
  while (i < bad.imu.size() || j < bad.ots.size()) {
    if (j >= bad.ots.size() || (i < bad.imu.size() && bad.imu[i].t_s <= bad.ots[j].t_rx_s)) {
      smoother.AddImu(bad.imu[i++]);
    } else {
      smoother.AddFrame(bad.ots[j++]);
    }
  }
  const std::vector<SmoothedState> states = smoother.Finish();
  const WindowedSmootherSummary& s = smoother.summary();
  EXPECT_EQ(s.imu_rejected, 2);
  // The duplicate, the later of the swapped pair and the empty frame are skipped.
  EXPECT_EQ(s.frames_skipped, clean.summary.frames_skipped + 3);
  EXPECT_EQ(static_cast<int64_t>(states.size()), s.states);
  for (const SmoothedState& x : states) ASSERT_TRUE(x.x.W_p_U.allFinite() && x.P_pose.allFinite());
  // Without its IMU guess (started from the point-set fit and the IMU prediction) it reaches
  // the same accuracy.
  const TrackingEvaluation ev = EvaluateTracking(session, SmoothSession(bad).estimate);
  EXPECT_LT(ev.outside_blackout.rms_m, 0.15e-3);
}

TEST(WindowedSmoother, FramesWaitForTheImuWhenTheLatencyIsShort) {
  TrackingSession session = ShortSession(6, 3.0);
  const SmootherResult late = SmoothSession(session);
  // The same frames stamped at their physical time, with no latency: each arrives before the
  // IMU sample after it.
  for (OtsFrame& f : session.ots) f.t_rx_s -= session.filter.ots.latency_s;
  session.filter.ots.latency_s = 0.0;
  const SmootherResult now = SmoothSession(session);
  ASSERT_EQ(now.states.size(), late.states.size());
  EXPECT_LT(LargestDifference_m(now.states, late.states, 0.0), 1e-7);
}

TEST(WindowedSmoother, StartsFromAGivenEkfEstimateAsFromItsOwn) {
  const TrackingSession session = ShortSession(7, 3.0);
  const TrackingEstimate ekf = ReplayTracking(session, TrackingMode::kTight);
  const SmootherResult own = SmoothSession(session), given = SmoothSession(session, {}, &ekf);
  ASSERT_EQ(own.states.size(), given.states.size());
  EXPECT_EQ(LargestDifference_m(own.states, given.states, 0.0), 0.0);
}

TEST(WindowedSmootherOptions, InvalidOptionsAreRejected) {
  WindowedSmootherOptions o;
  o.window_s = -1.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("window_s"), std::string::npos);
  EXPECT_THROW(WindowedSmoother(OtsImuEkfOptions{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp::calib
