#include "mocomp/core/displacement_observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

#include "mocomp/core/latency_span.h"
#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

constexpr double kDt = 1.0 / 3000.0;
constexpr int kStepsPerFrame = 50;  // 60 Hz OTS at 3 kHz

struct ObserverRig {
  SerialChain chain{testing::MiroLikeDh()};
  Pose W_T_B = MakePose({0.1, 0.5, 1.8}, {-1.6, 0.0, 0.3});
  Pose H_T_M = MakePose({0.0, 0.0, 0.1});
  // The true marker pose for the chain at q with a true correction B_T_Bk (eq. 5).
  Pose TrueMarker(const JointVector& q, const Pose& B_T_Bk) const {
    return W_T_B * B_T_Bk * chain.ForwardKinematics(q) * H_T_M;
  }
};

// Runs the observer for `steps` cycles with q(t) and the true correction E(t); OTS frames are
// taken every 50 cycles and received latency_s later. after_step(t) is called every cycle.
void RunObserverWith(const ObserverRig& s, DisplacementObserver* obs,
                     const std::function<Pose(double)>& E_of_t, double t0, int steps,
                     double latency_s, const std::function<JointVector(double)>& q_of_t,
                     bool frames, const std::function<void(double)>& after_step) {
  std::vector<std::pair<double, Pose>> pending;
  for (int k = 0; k < steps; ++k) {
    const double t = t0 + k * kDt;
    obs->AddRobotState(t, q_of_t(t));
    if (frames && k % kStepsPerFrame == 0)
      pending.push_back({t + latency_s, s.TrueMarker(q_of_t(t), E_of_t(t))});
    while (!pending.empty() && pending.front().first <= t + 1e-12) {
      obs->AddMarkerFrame(pending.front().first, pending.front().second);
      pending.erase(pending.begin());
    }
    obs->Step(t, kDt);
    if (after_step) after_step(t);
  }
}

// The same with a constant true correction E.
void RunObserver(const ObserverRig& s, DisplacementObserver* obs, const Pose& E, double t0,
                 int steps, double latency_s, const std::function<JointVector(double)>& q_of_t,
                 bool frames = true) {
  RunObserverWith(s, obs, [&E](double) { return E; }, t0, steps, latency_s, q_of_t, frames, {});
}

TEST(DisplacementObserver, ConvergesUnderConstantKinematicError) {
  const ObserverRig s;
  const Pose E = MakePose({0.8e-3, -0.5e-3, 0.3e-3}, {0.001, -0.002, 0.0015});
  DisplacementObserverOptions o;
  DisplacementObserver obs(s.chain, s.W_T_B, s.H_T_M, o);
  const JointVector q = testing::MidPosture();
  RunObserver(s, &obs, E, 0.0, 5 * 3000, o.ots.latency_s, [&](double) { return q; });
  // After 5 s = 15.7 time constants of the 0.5 Hz low-pass the error is below 1e-6 of it.
  EXPECT_TRUE(testing::IsNearPose(obs.B_T_Bk(), E, 1e-9, 1e-8));
  // The corrected target puts the true marker where it is wanted.
  const Pose W_T_M_des = MakePose({0.2, 0.4, 1.5}, {0.3, 0.2, 0.1});
  const Pose Bk_T_H_des = obs.HandTarget(W_T_M_des);
  EXPECT_TRUE(testing::IsNearPose(s.W_T_B * E * Bk_T_H_des * s.H_T_M, W_T_M_des, 1e-9, 1e-8));
}

TEST(DisplacementObserver, LatencyMatchingRemovesTheFakeErrorWhileTheRobotMoves) {
  const ObserverRig s;
  const JointVector q0 = testing::MidPosture();
  auto moving = [&](double t) {
    JointVector q = q0;
    q[0] += 0.3 * t;  // 0.3 rad/s on the first joint: about 0.2 m/s at the hand
    q[3] += 0.2 * t;
    return q;
  };
  DisplacementObserverOptions matched;
  DisplacementObserver good(s.chain, s.W_T_B, s.H_T_M, matched);
  RunObserver(s, &good, Pose::Identity(), 0.0, 3000, 0.030, moving);
  DisplacementObserverOptions unmatched = matched;
  unmatched.ots.latency_s = 0.0;  // compares each frame with the latest robot state
  unmatched.max_jump_m = unmatched.max_jump_rad = 1.0;
  DisplacementObserver bad(s.chain, s.W_T_B, s.H_T_M, unmatched);
  RunObserver(s, &bad, Pose::Identity(), 0.0, 3000, 0.030, moving);
  // Perfect kinematics: the matched observer sees no error (q is linear in t, so the
  // interpolation is exact); the unmatched one sees the 30 ms of motion as an error.
  EXPECT_LT(Distance(good.last_observation(), Pose::Identity()).translation_m, 1e-9);
  EXPECT_GT(Distance(bad.last_observation(), Pose::Identity()).translation_m, 3e-3);
  EXPECT_EQ(good.counters().accepted, bad.counters().accepted);
}

TEST(DisplacementObserver, HistoryFollowsALatencyLongerThanItsDefaultLength) {
  // The latency is set once: the history (0.25 s by default) grows to span it.
  const ObserverRig s;
  const Pose E = MakePose({0.8e-3, -0.5e-3, 0.3e-3}, {0.001, -0.002, 0.0015});
  DisplacementObserverOptions o;
  o.ots.latency_s = 1.0;
  std::string why;
  ASSERT_TRUE(o.IsValid(&why)) << why;
  EXPECT_GE(o.HistorySpan(), 1.0 + kLatencyMarginS);
  DisplacementObserver obs(s.chain, s.W_T_B, s.H_T_M, o);
  const JointVector q = testing::MidPosture();
  RunObserver(s, &obs, E, 0.0, 6 * 3000, o.ots.latency_s, [&](double) { return q; });
  // Every frame received after the first second found its robot state.
  EXPECT_EQ(obs.counters().outside_history, 0);
  EXPECT_GT(obs.counters().accepted, 250);
  EXPECT_TRUE(testing::IsNearPose(obs.B_T_Bk(), E, 1e-6, 1e-5));
}

TEST(DisplacementObserver, HoldsTheLastCorrectionDuringABlackout) {
  const ObserverRig s;
  const Pose E = MakePose({1e-3, 0.0, -0.5e-3}, {0.0, 0.002, 0.0});
  DisplacementObserverOptions o;
  DisplacementObserver obs(s.chain, s.W_T_B, s.H_T_M, o);
  const JointVector q = testing::MidPosture();
  RunObserver(s, &obs, E, 0.0, 5 * 3000, o.ots.latency_s, [&](double) { return q; });
  ASSERT_FALSE(obs.Holding(5.0 - kDt));
  const Pose before = obs.B_T_Bk();
  RunObserver(
      s, &obs, E, 5.0, 2 * 3000, o.ots.latency_s, [&](double) { return q; }, false);
  EXPECT_TRUE(obs.Holding(7.0));
  // It converged before the blackout, so holding what it had keeps the true correction.
  EXPECT_TRUE(testing::IsNearPose(obs.B_T_Bk(), before, 1e-9, 1e-9));
  EXPECT_TRUE(testing::IsNearPose(obs.B_T_Bk(), E, 1e-9, 1e-8));
}

TEST(DisplacementObserver, RejectsNaNStaleFramesAndImplausibleJumps) {
  const ObserverRig s;
  DisplacementObserverOptions o;
  DisplacementObserver obs(s.chain, s.W_T_B, s.H_T_M, o);
  const JointVector q = testing::MidPosture();
  for (int k = 0; k < 1500; ++k) obs.AddRobotState(k * kDt, q);
  Pose nan_pose = Pose::Identity();
  nan_pose.translation().x() = std::nan("");
  EXPECT_EQ(obs.AddMarkerFrame(0.4, nan_pose), ObservationResult::kNotFinite);
  // 0.5 s of history at 3 kHz keeps 0.25 s: a frame from t = 0.1 is gone.
  EXPECT_EQ(obs.AddMarkerFrame(0.13, s.TrueMarker(q, Pose::Identity())),
            ObservationResult::kOutsideHistory);
  EXPECT_EQ(obs.AddMarkerFrame(0.9, s.TrueMarker(q, Pose::Identity())),
            ObservationResult::kOutsideHistory);
  const Pose far = MakePose({0.05, 0.0, 0.0});
  EXPECT_EQ(obs.AddMarkerFrame(0.4, s.TrueMarker(q, far)), ObservationResult::kImplausibleJump);
  EXPECT_EQ(obs.AddMarkerFrame(0.4, s.TrueMarker(q, Pose::Identity())),
            ObservationResult::kAccepted);
  EXPECT_EQ(obs.counters().not_finite, 1);
  EXPECT_EQ(obs.counters().outside_history, 2);
  EXPECT_EQ(obs.counters().implausible_jump, 1);
  EXPECT_EQ(obs.counters().accepted, 1);
}

TEST(DisplacementObserver, SpeedSchedulingRaisesTheCutoffOnlyWhileMoving) {
  const ObserverRig s;
  DisplacementObserverOptions o;
  DisplacementObserver obs(s.chain, s.W_T_B, s.H_T_M, o);
  const JointVector q0 = testing::MidPosture();
  RunObserver(s, &obs, Pose::Identity(), 0.0, 3000, o.ots.latency_s, [&](double) { return q0; });
  EXPECT_NEAR(obs.current_cutoff_hz(), o.cutoff_hz, 1e-9);
  RunObserver(s, &obs, Pose::Identity(), 1.0, 3000, o.ots.latency_s, [&](double t) {
    JointVector q = q0;
    q[0] += 0.1 * (t - 1.0);
    return q;
  });
  // Joint 0 turns the hand on a circle at 0.1 rad/s: a constant speed, from the kinematics.
  JointVector q1 = q0;
  q1[0] += 1e-4;
  const PoseDistance d = Distance(s.chain.ForwardKinematics(q0), s.chain.ForwardKinematics(q1));
  const double v_mps = 0.1 / 1e-4 * (d.translation_m + o.characteristic_length_m * d.rotation_rad);
  const double expected_hz =
      std::min(o.max_cutoff_hz, o.cutoff_hz + o.speed_gain_hz_per_mps * v_mps);
  ASSERT_GT(expected_hz, o.cutoff_hz + 0.1);
  EXPECT_NEAR(obs.current_cutoff_hz(), expected_hz, 0.01 * expected_hz);
}

// Frames whose correction alternates by +-0.1 mm (as OTS noise does): one pole changes its
// velocity in a step at every frame, two poles only gradually.
TEST(DisplacementObserver, TwoPolesMoveTheCorrectionWithoutVelocityStepsAtFrames) {
  const ObserverRig s;
  const JointVector q = testing::MidPosture();
  auto largest_velocity_step_mps = [&](int poles) {
    DisplacementObserverOptions o;
    o.lowpass_poles = poles;
    DisplacementObserver obs(s.chain, s.W_T_B, s.H_T_M, o);
    const auto E_of_t = [](double t) {
      const int frame = static_cast<int>(std::lround(t / (kStepsPerFrame * kDt)));
      return MakePose({frame % 2 ? 1e-4 : -1e-4, 0.0, 0.0});
    };
    Eigen::Vector3d last_p = Eigen::Vector3d::Zero(), last_v = Eigen::Vector3d::Zero();
    double largest = 0.0;
    int cycles = 0;
    RunObserverWith(
        s, &obs, E_of_t, 0.0, 3 * 3000, o.ots.latency_s, [&](double) { return q; }, true,
        [&](double t) {
          const Eigen::Vector3d p = obs.B_T_Bk().translation();
          const Eigen::Vector3d v = (p - last_p) / kDt;
          if (++cycles > 2 && t > 1.0) largest = std::max(largest, (v - last_v).norm());
          last_p = p;
          last_v = v;
        });
    return largest;
  };
  const double one = largest_velocity_step_mps(1), two = largest_velocity_step_mps(2);
  std::printf("largest velocity step of the correction: one pole %.3g m/s, two poles %.3g m/s\n",
              one, two);
  // One pole: alpha * 0.2 mm / dt = 0.6 mm/s at 0.5 Hz; two poles change their velocity by
  // about (2 pi 1 Hz)^2 dt times the 0.1 mm offset per cycle, 1000 times less.
  EXPECT_GT(one, 3e-4);
  EXPECT_LT(two, 0.01 * one);
}

}  // namespace
}  // namespace mocomp
