#include "mocomp/sim/tracking_experiment.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/offline/tracking_replay.h"

namespace mocomp::sim {
namespace {

// 12 s: two markers for 3 s, one for 2 s, a 0.4 s blackout.
TrackingScenario Short() {
  TrackingScenario s = TrackingScenario::Default();
  s.duration_s = 12.0;
  s.phases = {{3.0, 6.0, {0, 1}}, {7.0, 9.0, {2}}, {10.0, 10.4, {}}};
  s.seed = 4;
  return s;
}

class TrackingOnAShortSession : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    session_ = new TrackingSession(SimulateTrackingSession(Short()));
    for (TrackingMode m : {TrackingMode::kTight, TrackingMode::kLoose, TrackingMode::kOtsOnly}) {
      eval_[static_cast<int>(m)] = EvaluateTracking(*session_, ReplayTracking(*session_, m));
    }
  }
  static void TearDownTestSuite() { delete session_; }
  static const TrackingEvaluation& Eval(TrackingMode m) { return eval_[static_cast<int>(m)]; }
  static TrackingSession* session_;
  static TrackingEvaluation eval_[3];
};
TrackingSession* TrackingOnAShortSession::session_ = nullptr;
TrackingEvaluation TrackingOnAShortSession::eval_[3];

TEST_F(TrackingOnAShortSession, TightlyCoupledBeatsLooseAndOtsOnlyMostOfAllWithFewMarkers) {
  const TrackingEvaluation& tight = Eval(TrackingMode::kTight);
  for (TrackingMode m : {TrackingMode::kLoose, TrackingMode::kOtsOnly}) {
    const TrackingEvaluation& other = Eval(m);
    EXPECT_LT(tight.outside_blackout.rms_m, other.outside_blackout.rms_m) << TrackingModeName(m);
    EXPECT_LT(tight.outside_blackout.max_m, other.outside_blackout.max_m) << TrackingModeName(m);
    EXPECT_LT(tight.one_two.max_m * 10.0, other.one_two.max_m) << TrackingModeName(m);
  }
  // With one or two markers the tight filter stays near its noise level (measured ~1.3 mm max
  // with the design's 2 mg/sqrt(Hz) accelerometer).
  EXPECT_LT(tight.one_two.max_m, 2.0e-3);
  EXPECT_LT(tight.outside_blackout.rms_rad, 0.1 * M_PI / 180.0);
}

TEST_F(TrackingOnAShortSession, LatencyIsCompensated) {
  EXPECT_LE(std::abs(Eval(TrackingMode::kTight).lag_s), 0.002);
  // The OTS alone lags by its 30 ms latency plus the age of the held frame.
  EXPECT_GT(Eval(TrackingMode::kOtsOnly).lag_s, 0.025);
}

TEST(TrackingLatency, ALatencyLongerThanTheDefaultBufferIsCompensatedToo) {
  TrackingScenario sc = Short();
  sc.duration_s = 8.0;
  sc.phases.clear();
  sc.seed = 3;
  sc.ots.latency_s = 0.3;  // the EKF's default buffer is 0.25 s
  const TrackingSession session = SimulateTrackingSession(sc);
  EXPECT_GT(session.filter.BufferSpan(), sc.ots.latency_s);
  const TrackingEvaluation e =
      EvaluateTracking(session, ReplayTracking(session, TrackingMode::kTight));
  // The 0.3 s prediction costs accuracy (3 mm RMS, seeds 1-5) but neither lag nor consistency
  // (lag 0-6 ms over seeds 1-5 against 300 ms uncompensated; NEES 95-98 % in bounds).
  EXPECT_LE(std::abs(e.lag_s), 0.01);
  EXPECT_GE(e.nees_in_bounds, 0.9);
}

TEST_F(TrackingOnAShortSession, FilterIsConsistent) {
  const TrackingEvaluation& e = Eval(TrackingMode::kTight);
  EXPECT_GE(e.nees_in_bounds, 0.9);
  EXPECT_GE(e.nis_in_bounds, 0.9);
  EXPECT_NEAR(e.nees_mean, 6.0, 1.5);
  EXPECT_NEAR(e.nis_mean_per_dof, 1.0, 0.25);
  EXPECT_GT(e.blackout.n, 150);
}

// The blackout's largest |error| / 3 sigma is one draw per run (the largest of 0.4 s on three
// axes), which a consistent filter takes above 1 on a few runs in a hundred: as the issue asks,
// its median over five seeds stays inside the bound, and no seed goes past 3.75 sigma.
TEST(TrackingBlackout, ErrorStaysInsideTheFiltersThreeSigmaBoundOnTheMedianOfFiveSeeds) {
  std::vector<double> ratios;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    TrackingScenario s = Short();
    s.seed = seed;
    const TrackingSession session = SimulateTrackingSession(s);
    const TrackingEvaluation e =
        EvaluateTracking(session, ReplayTracking(session, TrackingMode::kTight));
    ASSERT_GT(e.blackout.n, 150);
    ratios.push_back(e.blackout_sigma_ratio);
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LE(ratios[2], 1.0) << "seeds 1-5, sorted: " << ::testing::PrintToString(ratios);
  EXPECT_LE(ratios[4], 1.25) << ::testing::PrintToString(ratios);
}

TEST_F(TrackingOnAShortSession, ErrorGrowsAsMarkersAreHiddenAndIsWorstInDepth) {
  const TrackingEvaluation& e = Eval(TrackingMode::kTight);
  ASSERT_GT(e.two.n, 1000);  // 3 s of two markers, 2 s of one
  ASSERT_GT(e.one.n, 700);
  EXPECT_EQ(e.one.n + e.two.n, e.one_two.n);
  // The floors of the 1-D study (scripts/studies/accel_state_1d.py) are 0.28, 0.33 and 0.40 mm
  // with 4, 2 and 1 markers; each phase is seconds long, so only the order is asserted.
  EXPECT_LT(e.three_plus.rms_m, e.two.rms_m);
  EXPECT_LT(e.two.rms_m, e.one.rms_m);
  for (const PoseErrorStats* s : {&e.three_plus, &e.two, &e.one}) {
    EXPECT_GT(s->rms_along_m, 1.2 * s->rms_across_m);  // 1-D floors: 1.65-1.75 x
  }
}

TEST_F(TrackingOnAShortSession, SessionHasTheScheduledOcclusions) {
  int few = 0, none = 0, all = 0;
  for (const OtsFrame& f : session_->ots) {
    const double t = session_->filter.ots.CaptureTime(f.t_rx_s);
    if (t >= 7.0 && t < 9.0) few += f.num_markers <= 1;
    if (t >= 10.0 && t < 10.4) none += f.num_markers == 0;
    if (t < 3.0) all += f.num_markers == 4;
  }
  EXPECT_EQ(few, 120);
  EXPECT_EQ(none, 24);
  EXPECT_GT(all, 170);  // reflections and low quality are rare, but occlusion is not random
}

TEST(StereoOts, TriangulationNoiseMatchesItsModel) {
  StereoOts ots(StereoOtsOptions::Default(), 5);
  const MarkerBody one{{{0.0, 0.0, 0.0}}};
  StereoOtsOptions o = StereoOtsOptions::Default();
  o.reflection_probability = 0.0;
  StereoOts clean(o, 6);
  const Pose at = Pose(Eigen::Translation3d(0.0, 0.05, 1.9));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  const int n = 4000;
  std::vector<MarkerObservation> obs;
  for (int k = 0; k < n; ++k) {
    clean.Observe(one, at, &obs);
    ASSERT_EQ(obs.size(), 1u);
    const Eigen::Vector3d e = obs[0].W_p - at.translation();
    sum += e;
    sq += e.cwiseAbs2();
  }
  const Eigen::Vector3d sd = (sq / n - (sum / n).cwiseAbs2()).cwiseSqrt();
  const Eigen::Matrix3d model_cov = clean.MarkerCovariance(at.translation());
  const Eigen::Vector2d model = clean.NoiseAt(at.translation());
  // 4000 samples give a standard deviation to about 2 percent; allow 6.
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sd[a], std::sqrt(model_cov(a, a)), 0.06 * std::sqrt(model_cov(a, a))) << a;
  }
  EXPECT_NEAR(model.x(), 1.0e-4, 0.1e-4);  // DESIGN.md: 0.1 mm across,
  EXPECT_NEAR(model.y(), 3.0e-4, 0.3e-4);  // 0.3 mm along the line of sight
}

TEST(StereoOts, AnOccluderOnTheLineOfSightHidesTheMarker) {
  StereoOts ots(StereoOtsOptions::Default(), 1);
  const Eigen::Vector3d marker(0.0, 0.0, 1.9);
  EXPECT_TRUE(ots.Visible(marker));
  ots.SetOccluders({{Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(0.5, 0.1, 0.01)}});
  EXPECT_FALSE(ots.Visible(marker));
  ots.SetOccluders({{Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d(0.05, 0.05, 0.05)}});
  EXPECT_TRUE(ots.Visible(marker));
}

TEST(ImuModel, ReadsGravityAndRotationOfAConstantMotion) {
  struct Spin : TargetMotion {
    Pose W_T_O(double t) const override {
      Pose T = Pose::Identity();
      T.linear() = Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      return T;
    }
  } spin;
  ImuModelOptions o;
  o.gyro_noise_density = o.accel_noise_density = 0.0;
  o.gyro_bias_walk = o.accel_bias_walk = 0.0;
  o.initial_gyro_bias_sigma = o.initial_accel_bias_sigma = 0.0;
  const Eigen::Vector3d W_g(0.0, 0.0, -9.81);
  ImuModel imu(o, Pose::Identity(), W_g, 1);
  const ImuSample s = imu.Sample(spin, 1.0);
  EXPECT_NEAR((s.U_w - Eigen::Vector3d(0, 0, 0.5)).norm(), 0.0, 1e-8);
  EXPECT_NEAR((s.U_a - Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0, 1e-6);  // a - g, at rest
}

}  // namespace
}  // namespace mocomp::sim
