#include "mocomp/sim/task_space_experiment.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace mocomp::sim {
namespace {

// A short fast move: 1.6 s of simulated time per run.
TaskSpaceExperimentOptions ShortMove() {
  TaskSpaceExperimentOptions o;
  o.distance_m = 0.03;
  o.settle_before_s = 0.3;
  o.hold_after_s = 1.0;
  o.steady_window_s = 0.3;
  o.seed = 7;
  return o;
}

double Rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

TEST(TaskSpaceExperiment, UncorrectedRobotDriftsByAboutAMillimetrePer100mm) {
  // The full 100 mm fast move of the paper (about 0.2 s of CPU per run).
  TaskSpaceExperimentOptions o;
  o.hold_after_s = 1.5;
  const TaskSpaceRun off = RunTaskSpaceMove(o, o.fast_speed_mps, false);
  const TaskSpaceRun on = RunTaskSpaceMove(o, o.fast_speed_mps, true);
  ASSERT_TRUE(off.summary.stable && on.summary.stable);
  // The range for the uncorrected robot: 0.5 to 2 mm.
  EXPECT_GT(off.summary.steady_error_m, 0.5e-3);
  EXPECT_LT(off.summary.steady_error_m, 2.0e-3);
  // With the observer: below 0.05 mm, settled within 0.3 s of the stop.
  EXPECT_LT(on.summary.steady_error_m, 0.05e-3);
  EXPECT_LT(on.summary.settle_time_s, 0.3);
}

TEST(TaskSpaceExperiment, ObserverChangesNothingWithAPerfectModel) {
  TaskSpaceExperimentOptions o = ShortMove();
  o.scenario.perfect_model = true;
  const TaskSpaceRun off = RunTaskSpaceMove(o, o.fast_speed_mps, false);
  const TaskSpaceRun on = RunTaskSpaceMove(o, o.fast_speed_mps, true);
  ASSERT_EQ(off.samples.size(), on.samples.size());
  std::vector<double> diff;
  for (size_t i = 0; i < on.samples.size(); ++i) {
    diff.push_back((on.samples[i].W_e_p - off.samples[i].W_e_p).norm());
  }
  // The only difference is the OTS noise that the low-pass lets through. "Within the sensor
  // noise": below the noise of one OTS frame, 0.15 mm along the line of sight at the centroid
  // of 4 markers (0.3 mm per marker / sqrt(4)), and never above one marker's noise.
  EXPECT_LT(Rms(diff), 0.15e-3);
  EXPECT_LT(*std::max_element(diff.begin(), diff.end()), 0.3e-3);
  EXPECT_LT(off.summary.steady_error_m, 0.01e-3) << "a perfect model needs no correction";
  EXPECT_LT(on.summary.steady_error_m, 0.05e-3);
}

TEST(TaskSpaceExperiment, HoldsTheCorrectionAndStaysStableDuringATwoSecondOtsDropout) {
  TaskSpaceExperimentOptions o = ShortMove();
  o.settle_before_s = 2.0;  // the observer has converged when the OTS drops out
  o.hold_after_s = 3.5;
  o.dropout_start_s = 2.2;  // during and after the move
  o.dropout_duration_s = 2.0;
  const TaskSpaceRun on = RunTaskSpaceMove(o, o.fast_speed_mps, true);
  const TaskSpaceRun off = RunTaskSpaceMove(o, o.fast_speed_mps, false);
  ASSERT_TRUE(on.summary.stable);
  EXPECT_GE(on.summary.ots_frames_lost, 115);  // 2 s at 60 Hz
  // During the dropout the correction is held: it barely moves and the observer says so.
  Vector6d at_start = Vector6d::Zero(), at_end = Vector6d::Zero();
  bool holding_seen = false;
  for (const TaskSpaceSample& s : on.samples) {
    if (s.t_s <= 2.2 + o.scenario.ots.latency_s + 0.15) at_start = s.B_xi_Bk;
    if (s.t_s <= 4.2) at_end = s.B_xi_Bk;
    if (s.t_s > 2.5 && s.t_s < 4.2) holding_seen |= s.observer_holding;
  }
  EXPECT_TRUE(holding_seen);
  EXPECT_LT((at_end - at_start).norm(), 1e-12);
  // After the OTS returns the loop converges again, and it beats the uncorrected robot.
  EXPECT_LT(on.summary.steady_error_m, 0.05e-3);
  EXPECT_LT(on.summary.steady_error_m, off.summary.steady_error_m);
}

TEST(TaskSpaceExperiment, SameSeedGivesTheSameRun) {
  const TaskSpaceExperimentOptions o = ShortMove();
  const TaskSpaceRun a = RunTaskSpaceMove(o, o.fast_speed_mps, true);
  const TaskSpaceRun b = RunTaskSpaceMove(o, o.fast_speed_mps, true);
  EXPECT_EQ(a.summary.steady_error_m, b.summary.steady_error_m);
  EXPECT_EQ(a.samples.back().W_p_true, b.samples.back().W_p_true);
}

TEST(TaskSpaceExperimentOptions, RejectsInvalidOptions) {
  TaskSpaceExperimentOptions o;
  o.steady_window_s = 10.0;  // longer than the hold
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(RunTaskSpaceMove(o, 0.1, true), std::invalid_argument);
  o = TaskSpaceExperimentOptions();
  o.scenario.robot_markers.markers.resize(2);
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("3 or more markers"), std::string::npos);
}

}  // namespace
}  // namespace mocomp::sim
