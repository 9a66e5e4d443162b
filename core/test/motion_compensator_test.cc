#include "mocomp/core/motion_compensation.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "mocomp/core/random_vector.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

// A chest's 0.25 Hz cycle with its second harmonic (m), and its velocity (m/s).
Eigen::Vector3d Chest(double t) {
  const double w = 2.0 * M_PI * 0.25 * t;
  return 1e-3 * Eigen::Vector3d(5.0 * std::sin(w) + 1.0 * std::sin(2.0 * w + 0.3),
                                2.0 * std::cos(w), -4.0 * std::sin(w + 0.5));
}
Eigen::Vector3d ChestVelocity(double t) {
  const double w = 2.0 * M_PI * 0.25, a = w * t;
  return 1e-3 * w *
         Eigen::Vector3d(5.0 * std::cos(a) + 2.0 * std::cos(2.0 * a + 0.3), -2.0 * std::sin(a),
                         -4.0 * std::cos(a + 0.5));
}

constexpr double kCycleS = 0.001, kFramePeriodS = 1.0 / 60.0, kLatencyS = 0.03;

// The estimate a filter would give at robot time t: the frame captured kLatencyS before its
// newest time as it was fused (0.05 mm off), and the pose now, predicted across the latency with
// a velocity known to 4 mm/s (both errors drawn once a frame).
struct FakeFilter {
  std::mt19937 rng{3};
  std::normal_distribution<double> frame_noise{0.0, 5e-5}, velocity_noise{0.0, 4e-3};
  int frame = -1;
  Eigen::Vector3d W_p_frame, W_dv;

  TargetEstimate At(double t_s, double frames_end_s = 1e300) {
    const int newest = static_cast<int>(std::floor((std::min(t_s, frames_end_s) - kLatencyS) /
                                                   kFramePeriodS));
    if (newest != frame) {
      frame = newest;
      W_p_frame = Chest(frame * kFramePeriodS) + DrawVector<3>(frame_noise, rng);
      W_dv = DrawVector<3>(velocity_noise, rng);
    }
    TargetEstimate e;
    e.initialised = true;
    const double capture_s = frame * kFramePeriodS;
    e.W_p_O_at_frame = W_p_frame;
    e.frame_age_s = t_s - capture_s;
    e.frame_period_s = kFramePeriodS;
    e.W_v_O = ChestVelocity(t_s) + W_dv;
    e.W_T_O.translation() = W_p_frame + (ChestVelocity(capture_s) + W_dv) * e.frame_age_s;
    e.time_since_frame_s = std::max(0.0, t_s - frames_end_s);
    return e;
  }
};

MotionCompensatorOptions Breathing(bool respiratory) {
  MotionCompensatorOptions o;
  o.predictive_cutoff_hz = 5.0;
  o.respiratory_prediction = respiratory;
  return o;
}

// The predicted target (the desired pose before the low-pass, with O_T_M_des = identity)
// against the true target at the time it is predicted for, after 30 s of learning.
TEST(MotionCompensator, RespiratoryPredictionBeatsTheVelocityOnAPeriodicTarget) {
  double e2[2] = {0.0, 0.0};
  int n = 0;
  double weight = 0.0;
  for (bool respiratory : {false, true}) {
    MotionCompensator c(Breathing(respiratory));
    c.Reset(Pose::Identity());
    FakeFilter filter;
    n = 0;
    for (double t = kCycleS; t < 60.0; t += kCycleS) {
      c.Step(kCycleS, filter.At(t), Pose::Identity());
      if (t < 30.0) continue;
      e2[respiratory] +=
          (c.desired().translation() - Chest(t + c.prediction_horizon_s())).squaredNorm();
      ++n;
    }
    if (respiratory) weight = c.respiratory_weight();
  }
  printf("predicted target RMS: velocity %.4f mm, respiratory model %.4f mm (weight %.2f)\n",
         1e3 * std::sqrt(e2[0] / n), 1e3 * std::sqrt(e2[1] / n), weight);
  EXPECT_LT(e2[1], 0.5 * e2[0]);
  EXPECT_GT(weight, 0.5);
}

// When the frames stop, the model's newest frame falls behind: two periods later the command is
// the velocity's prediction alone, exactly that of a compensator without the model.
TEST(MotionCompensator, RespiratoryPredictionFallsBackToTheVelocityWhenFramesStop) {
  MotionCompensator with(Breathing(true)), without(Breathing(false));
  with.Reset(Pose::Identity());
  without.Reset(Pose::Identity());
  FakeFilter a, b;
  const double frames_end_s = 20.0;
  double weight_before = 0.0;
  for (double t = kCycleS; t < 21.0; t += kCycleS) {
    with.Step(kCycleS, a.At(t, frames_end_s), Pose::Identity());
    without.Step(kCycleS, b.At(t, frames_end_s), Pose::Identity());
    if (t < frames_end_s) weight_before = with.respiratory_weight();
  }
  EXPECT_GT(weight_before, 0.5);
  EXPECT_EQ(with.respiratory_weight(), 0.0);
  EXPECT_LT((with.desired().translation() - without.desired().translation()).norm(), 1e-15);
}

// Real-time code does not throw: a frame age no predictor takes (20 s, NaN) leaves the velocity
// to predict.
TEST(MotionCompensator, RespiratoryPredictionIgnoresAFrameAgeItCannotUse) {
  for (double age_s : {20.0, std::nan("")}) {
    MotionCompensator with(Breathing(true)), without(Breathing(false));
    with.Reset(Pose::Identity());
    without.Reset(Pose::Identity());
    FakeFilter a, b;
    for (double t = kCycleS; t < 1.0; t += kCycleS) {
      TargetEstimate ea = a.At(t), eb = b.At(t);
      ea.frame_age_s = eb.frame_age_s = age_s;
      ASSERT_NO_THROW(with.Step(kCycleS, ea, Pose::Identity()));
      without.Step(kCycleS, eb, Pose::Identity());
      ASSERT_EQ(with.respiratory_weight(), 0.0);
      ASSERT_EQ(with.desired().translation(), without.desired().translation());
    }
  }
}

TEST(MotionCompensatorOptions, RejectsARespiratoryModelThatCannotWork) {
  MotionCompensatorOptions o;
  o.respiratory_order = 0;
  EXPECT_FALSE(o.IsValid(nullptr));
  o = MotionCompensatorOptions();
  o.respiratory_step_s = 0.0;
  EXPECT_THROW(MotionCompensator{o}, std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
