#include "mocomp/sim/motion_compensation_experiment.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

namespace mocomp::sim {
namespace {

// 8 s of motion (about 2.5 s of CPU per run).
MotionCompensationOptions Short() {
  MotionCompensationOptions o;
  o.scenario.duration_s = 8.0;
  o.scenario.target.phases = {{3.0, 5.0, {0, 2}}};
  o.scenario.seed = 3;
  return o;
}

void ExpectBoundedCommand(const MotionCompensationSummary& s, const MotionCompensatorOptions& c) {
  EXPECT_TRUE(s.stable);
  EXPECT_LE(s.max_command_speed_mps, c.supervisor.max_speed_mps + 1e-9);
  EXPECT_LE(s.max_command_accel_mps2, c.supervisor.max_accel_mps2 + 1e-6);
  EXPECT_LE(s.max_joint_speed_radps, 2.0 + 1e-9);  // the IK's joint speed limit
}

TEST(MotionCompensationScenario, TargetIsSeenByTheRobotsOts) {
  MotionCompensationScenario sc = MotionCompensationScenario::Default();
  sc.robot.ots.rate_hz = 120.0;
  sc.robot.ots.latency_s = 0.012;
  sc.robot.ots.quality_min = 0.7;
  sc.target.ots.latency_s = 0.5;  // not read: one OTS sees both bodies
  sc.seed = 9;
  const TrackingScenario target = sc.Target();
  EXPECT_EQ(target.ots.rate_hz, 120.0);
  EXPECT_EQ(target.ots.latency_s, 0.012);
  EXPECT_EQ(target.ots.quality_min, 0.7);
  EXPECT_EQ(target.seed, 9u);
  // The filter models the frames' latency as the OTS has it.
  const OtsImuEkfOptions filter = TargetSensors(target).FilterOptions();
  EXPECT_EQ(filter.ots.latency_s, 0.012);
  EXPECT_EQ(filter.ots.rate_hz, 120.0);
}

TEST(MotionCompensation, PredictiveModeBeatsThePapersStructure) {
  const MotionCompensationOptions o = Short();
  const MotionCompensationRun paper = RunMotionCompensation(o, CompensationMode::kPaper);
  const MotionCompensationRun pred = RunMotionCompensation(o, CompensationMode::kPredictive);
  // The paper's order of magnitude: below 5 mm and within +-1 deg.
  EXPECT_LT(paper.summary.tool_error_mm.max, 5.0);
  EXPECT_LT(paper.summary.tool_error_deg.max, 1.0);
  EXPECT_LT(pred.summary.tool_error_mm.rms, 0.7 * paper.summary.tool_error_mm.rms);
  EXPECT_LT(pred.summary.tool_error_deg.max, 0.3);
  EXPECT_EQ(pred.summary.holds, 0);
  ExpectBoundedCommand(pred.summary, o.compensator);
}

TEST(MotionCompensation, AdaptiveVelocityHelpsOnBreathingMotion) {
  MotionCompensationOptions o = Short();
  o.scenario.target.breathing = true;
  o.compensator.velocity_noise_mps = 0.0;  // the adaptive velocity alone
  o.compensator.adaptive_velocity = false;
  const MotionCompensationRun ekf_velocity =
      RunMotionCompensation(o, CompensationMode::kPredictive);
  o.compensator.adaptive_velocity = true;
  const MotionCompensationRun adaptive = RunMotionCompensation(o, CompensationMode::kPredictive);
  std::printf("breathing, predictive: RMS %.3f mm with the EKF's velocity, %.3f mm adaptive\n",
              ekf_velocity.summary.tool_error_mm.rms, adaptive.summary.tool_error_mm.rms);
  // The EKF's velocity noise times the 40 ms prediction is most of the error on slow motion.
  EXPECT_LT(adaptive.summary.tool_error_mm.rms, 0.8 * ekf_velocity.summary.tool_error_mm.rms);
  ExpectBoundedCommand(adaptive.summary, o.compensator);
}

TEST(MotionCompensation, ShrinkingASlowVelocityHelpsOnBreathingMotion) {
  MotionCompensationOptions o = Short();
  o.scenario.target.breathing = true;
  o.compensator.velocity_noise_mps = 0.0;
  const MotionCompensationRun full = RunMotionCompensation(o, CompensationMode::kPredictive);
  o.compensator.velocity_noise_mps = MotionCompensatorOptions().velocity_noise_mps;
  const MotionCompensationRun shrunk = RunMotionCompensation(o, CompensationMode::kPredictive);
  std::printf("breathing, predictive: RMS %.3f mm with the whole velocity, %.3f mm shrunk\n",
              full.summary.tool_error_mm.rms, shrunk.summary.tool_error_mm.rms);
  EXPECT_LT(shrunk.summary.tool_error_mm.rms, 0.97 * full.summary.tool_error_mm.rms);
}

// The respiratory model needs a few cycles to learn (and gives way to the velocity until then):
// 20 s of the simulator's breathing, against the velocity's prediction alone.
TEST(MotionCompensation, RespiratoryPredictionHelpsOnBreathingMotion) {
  MotionCompensationOptions o = Short();
  o.scenario.duration_s = 20.0;
  o.scenario.target.breathing = true;
  o.scenario.target.phases = {};
  const MotionCompensationRun velocity = RunMotionCompensation(o, CompensationMode::kPredictive);
  o.compensator.respiratory_prediction = true;
  const MotionCompensationRun model = RunMotionCompensation(o, CompensationMode::kPredictive);
  std::printf("breathing, predictive: RMS %.3f mm with the velocity, %.3f mm with the model\n",
              velocity.summary.tool_error_mm.rms, model.summary.tool_error_mm.rms);
  EXPECT_LT(model.summary.tool_error_mm.rms, 0.7 * velocity.summary.tool_error_mm.rms);  // 0.51
  EXPECT_LE(model.summary.tool_error_mm.max, velocity.summary.tool_error_mm.max);
  ExpectBoundedCommand(model.summary, o.compensator);
}

TEST(MotionCompensation, DesiredRelativeTrajectoryIsFollowedWithoutLag) {
  MotionCompensationOptions o = Short();
  const MotionCompensationRun constant = RunMotionCompensation(o, CompensationMode::kPredictive);
  // The virtual tool approaches from 0.15 m to 0.05 m at 25 mm/s: 1 mm behind if it lagged by
  // the 40 ms the compensator predicts the target.
  o.scenario.O_T_M_des = PoseTrajectory({2.0, 6.0}, {Pose(Eigen::Translation3d(0.0, 0.0, 0.15)),
                                                     Pose(Eigen::Translation3d(0.0, 0.0, 0.05))});
  const MotionCompensationRun approach = RunMotionCompensation(o, CompensationMode::kPredictive);
  std::printf("predictive RMS %.3f mm with a constant virtual tool, %.3f mm approaching\n",
              constant.summary.tool_error_mm.rms, approach.summary.tool_error_mm.rms);
  // Without the look-ahead the RMS grew by half (0.995 against 0.648 mm, measured with the
  // one-pole observer).
  EXPECT_LT(approach.summary.tool_error_mm.rms, 1.05 * constant.summary.tool_error_mm.rms);
  EXPECT_EQ(approach.summary.holds, 0);
  ExpectBoundedCommand(approach.summary, o.compensator);
}

// The time by which the virtual tool leads the true target (ms; negative: it lags), from a
// least-squares fit of the tool error to the target's velocity over the logged samples.
double ToolLeadMs(const MotionCompensationRun& run) {
  double ev = 0.0, vv = 0.0;
  for (size_t i = 1; i + 1 < run.samples.size(); ++i) {
    const MotionCompensationSample& s = run.samples[i];
    if (s.t_s < 4.0) continue;  // after the settling and the ramp-in
    const Eigen::Vector3d v = (run.samples[i + 1].W_p_motion - run.samples[i - 1].W_p_motion) /
                              (run.samples[i + 1].t_s - run.samples[i - 1].t_s);
    ev += s.W_e_p.dot(v);
    vv += v.squaredNorm();
  }
  return 1e3 * ev / vv;
}

TEST(MotionCompensation, PredictiveToolNeitherLeadsNorLagsTheTarget) {
  MotionCompensationOptions o = Short();
  const MotionCompensationRun paper = RunMotionCompensation(o, CompensationMode::kPaper);
  const MotionCompensationRun shipped = RunMotionCompensation(o, CompensationMode::kPredictive);
  o.compensator.adaptive_velocity_gain = 1.0;
  const MotionCompensationRun ungained = RunMotionCompensation(o, CompensationMode::kPredictive);
  std::printf("tool lead: paper %.2f ms, predictive %.2f ms (%.2f ms with the velocity gain 1)\n",
              ToolLeadMs(paper), ToolLeadMs(shipped), ToolLeadMs(ungained));
  // The paper's 10 Hz low-pass lags by 1 / (2 pi 10 Hz) = 15.9 ms, which the fit must see.
  EXPECT_NEAR(ToolLeadMs(paper), -15.9, 1.5);
  EXPECT_LT(std::abs(ToolLeadMs(shipped)), 1.0);
}

TEST(MotionCompensation, TwoSecondBlackoutHoldsAndRecovers) {
  MotionCompensationOptions o = Short();
  o.scenario.blackout_start_s = 2.0;
  o.scenario.blackout_duration_s = 2.0;
  const MotionCompensationRun run = RunMotionCompensation(o, CompensationMode::kPredictive);
  ASSERT_GE(run.summary.holds, 1);
  // Without frames the position uncertainty passes 2 mm in about as long as the 0.25 s that
  // the supervisor waits for a frame: either reason is the blackout's.
  const std::string& why = run.summary.hold_reasons.front();
  EXPECT_TRUE(why == "no target frame for too long" || why == "target uncertainty too large")
      << why;
  ExpectBoundedCommand(run.summary, o.compensator);
  // Back on the target after the markers return.
  EXPECT_LT(run.summary.final_error_mm, 2.0);
  bool held = false;
  for (const auto& s : run.samples) held |= s.holding && s.t_s > 5.0 && s.t_s < 7.0;
  EXPECT_TRUE(held);
}

TEST(MotionCompensation, OutlierJumpOfTheTargetIsHeldAndRecovered) {
  MotionCompensationOptions o = Short();
  o.scenario.jump_start_s = 2.0;
  o.scenario.jump_duration_s = 0.5;
  o.scenario.jump_m = Eigen::Vector3d(0.02, 0.0, 0.0);
  const MotionCompensationRun run = RunMotionCompensation(o, CompensationMode::kPredictive);
  ExpectBoundedCommand(run.summary, o.compensator);
  // The EKF gates the shifted markers; the supervisor holds when no frame is fused for long,
  // and again when the estimate jumps; the command moves at bounded speed and acceleration
  // throughout and the robot is back on the target afterwards.
  EXPECT_GE(run.summary.holds, 1);
  EXPECT_LT(run.summary.final_error_mm, 2.0);
}

TEST(MotionCompensation, TargetLeavingTheWorkspaceIsHeldAtItsBorder) {
  MotionCompensationOptions o = Short();
  o.compensator.supervisor.workspace_half_extent_m = Eigen::Vector3d(0.03, 0.5, 0.5);
  const MotionCompensationRun run = RunMotionCompensation(o, CompensationMode::kPredictive);
  ASSERT_GE(run.summary.holds, 1);
  EXPECT_EQ(run.summary.hold_reasons.front(), "command outside the workspace");
  ExpectBoundedCommand(run.summary, o.compensator);
  EXPECT_LT(run.summary.motion_range_mm, 500.0);
}

}  // namespace
}  // namespace mocomp::sim
