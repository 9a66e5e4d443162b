// Covariance matching of the EKF's process noise (ProcessNoiseScale, OtsImuEkfOptions::
// process_noise).

#include "mocomp/core/process_noise_scale.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "mocomp/core/ots_imu_ekf.h"
#include "swing_motion.h"

namespace mocomp {
namespace {

using testing::BankOptions;
using testing::Feed;
using testing::SwingMotion;

constexpr double k30HzDt = 1.0 / 30.0;

TEST(ProcessNoiseScale, RisesWhileTheNisExceedsItsDegreesOfFreedomAndFallsBackToOne) {
  ProcessNoiseScale scale({/*time_constant_s=*/0.5, /*max_scale=*/100.0, /*nis_deadband=*/0.0});
  double t = 0.0;
  // 4 markers whose NIS is 3 times what the covariance says, for 1 s: the log of the scale
  // integrates (3 - 1) per time constant, so it would reach e^4 = 55.
  for (int k = 0; k <= 30; ++k, t += k30HzDt) scale.AddFrame(t, 3.0 * 12.0, 12);
  EXPECT_NEAR(scale.scale(), std::exp(4.0), 1e-9);
  for (int k = 0; k < 60; ++k, t += k30HzDt) scale.AddFrame(t, 3.0 * 12.0, 12);
  EXPECT_DOUBLE_EQ(scale.scale(), 100.0);  // at most max_scale
  // Innovations inside their covariance bring it back to the configured noise, not below.
  for (int k = 0; k < 300; ++k, t += k30HzDt) scale.AddFrame(t, 0.3 * 12.0, 12);
  EXPECT_DOUBLE_EQ(scale.scale(), 1.0);
}

TEST(ProcessNoiseScale, ANisWithinTheDeadbandMovesNothingAndBeyondItOnlyTheExcess) {
  ProcessNoiseScale scale({/*time_constant_s=*/0.5, /*max_scale=*/100.0, /*nis_deadband=*/1.0});
  double t = 0.0;
  for (int k = 0; k <= 30; ++k, t += k30HzDt) scale.AddFrame(t, 1.9 * 12.0, 12);
  EXPECT_DOUBLE_EQ(scale.scale(), 1.0);
  // 3 per degree of freedom for 1 s: (3 - 1 - 1) per time constant, e^2.
  for (int k = 0; k < 30; ++k, t += k30HzDt) scale.AddFrame(t, 3.0 * 12.0, 12);
  EXPECT_NEAR(scale.scale(), std::exp(2.0), 1e-9);
  // Within the band it holds; below 1 it comes down.
  for (int k = 0; k < 30; ++k, t += k30HzDt) scale.AddFrame(t, 1.5 * 12.0, 12);
  EXPECT_NEAR(scale.scale(), std::exp(2.0), 1e-9);
  for (int k = 0; k < 30; ++k, t += k30HzDt) scale.AddFrame(t, 0.5 * 12.0, 12);
  EXPECT_NEAR(scale.scale(), std::exp(1.0), 1e-9);
}

TEST(ProcessNoiseScale, AFrameOfFewerMarkersGetsADeadbandAsWideAsItsScatter) {
  // The NIS per degree of freedom of one marker (3 dof) scatters twice as much as that of four
  // (12 dof): the deadband 1 of four markers is 2 for one.
  ProcessNoiseScale one({/*time_constant_s=*/0.5, /*max_scale=*/100.0, /*nis_deadband=*/1.0});
  ProcessNoiseScale four({0.5, 100.0, 1.0});
  double t = 0.0;
  for (int k = 0; k <= 30; ++k, t += k30HzDt) {
    one.AddFrame(t, 2.9 * 3.0, 3);
    four.AddFrame(t, 2.9 * 12.0, 12);
  }
  EXPECT_DOUBLE_EQ(one.scale(), 1.0);
  EXPECT_NEAR(four.scale(), std::exp(2.0 * 0.9), 1e-9);
  // Beyond it only the excess: (4 - 1 - 2) per time constant for 1 s.
  for (int k = 0; k < 30; ++k, t += k30HzDt) one.AddFrame(t, 4.0 * 3.0, 3);
  EXPECT_NEAR(one.scale(), std::exp(2.0), 1e-9);
}

// A frame's fit residual when the markers' variance is `lateral` and `along` times the configured
// one and the factors are those of `scale` now: the residual's expectation under them.
MarkerFitResidual Fit(const ProcessNoiseScale& scale, double lateral, double along) {
  const double dof_lateral = 5.0, dof_along = 1.0;  // four markers facing the cameras
  return {lateral / scale.marker_noise_scale_lateral() * dof_lateral, dof_lateral,
          along / scale.marker_noise_scale_along() * dof_along, dof_along};
}

TEST(ProcessNoiseScale, TheMarkersFactorsLearnTheNoiseAcrossAndAlongTheLineOfSightApart) {
  ProcessNoiseScale scale({/*time_constant_s=*/0.1, /*max_scale=*/100.0, /*nis_deadband=*/0.5});
  double t = 0.0;
  // Innovations that match (NIS 1 per dof), markers four times as noisy across the line of
  // sight as configured and half as noisy along it: the lateral factor is the fits' mean from
  // the first fit on, the along one stays at its floor of 1, the motion's factor at 1.
  for (int k = 0; k <= 3; ++k, t += k30HzDt) scale.AddFrame(t, 12.0, 12, Fit(scale, 4.0, 0.5));
  EXPECT_DOUBLE_EQ(scale.scale(), 1.0);
  EXPECT_NEAR(scale.marker_noise_scale_lateral(), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(scale.marker_noise_scale_along(), 1.0);
}

TEST(ProcessNoiseScale, TheMarkersFactorsAverageTheFirstFitsThenFollowTenTimesSlower) {
  ProcessNoiseScale scale({/*time_constant_s=*/0.1, /*max_scale=*/100.0, /*nis_deadband=*/0.5});
  double t = 0.0;
  const auto frame = [&](double lateral) {  // NIS that match, a fit of `lateral` times R's
    scale.AddFrame(t, 12.0, 12, Fit(scale, lateral, 1.0));
    t += k30HzDt;
  };
  // The first frame only starts the clock; then fits of 2, 4 and 6 times the variance: their
  // mean.
  for (double lateral : {2.0, 2.0, 4.0, 6.0}) frame(lateral);
  EXPECT_NEAR(scale.marker_noise_scale_lateral(), 4.0, 1e-12);
  // After ten time constants' worth of frames (30 at 30 Hz), a noise that doubles: the factor
  // follows it as a first-order lag of ten time constants, 1 - 1/30 of the way left per frame.
  for (int k = 0; k < 40; ++k) frame(4.0);
  for (int k = 0; k < 30; ++k) frame(8.0);
  EXPECT_NEAR(scale.marker_noise_scale_lateral(), 8.0 - 4.0 * std::pow(1.0 - 1.0 / 30.0, 30),
              1e-9);
  EXPECT_DOUBLE_EQ(scale.scale(), 1.0);
  // Frames without a fit move nothing; fits that match bring it back down, not below 1.
  const double before = scale.marker_noise_scale_lateral();
  for (int k = 0; k < 30; ++k, t += k30HzDt) scale.AddFrame(t, 12.0, 12);
  EXPECT_DOUBLE_EQ(scale.marker_noise_scale_lateral(), before);
  for (int k = 0; k < 600; ++k) frame(0.5);
  EXPECT_DOUBLE_EQ(scale.marker_noise_scale_lateral(), 1.0);
}

TEST(ProcessNoiseScale, IgnoresFramesWithoutMarkersOrTimeAndStaysAtOneWhenOff) {
  ProcessNoiseScale off({/*time_constant_s=*/0.0, 100.0, 0.0});
  for (int k = 0; k < 100; ++k) off.AddFrame(k * k30HzDt, 1e3, 12);
  EXPECT_DOUBLE_EQ(off.scale(), 1.0);
  ProcessNoiseScale scale({0.5, 100.0, 0.0});
  scale.AddFrame(0.0, 36.0, 12);
  scale.AddFrame(1.0, 36.0, 12);  // one frame after a long gap: one time constant's worth
  EXPECT_NEAR(scale.scale(), std::exp(2.0), 1e-9);
  const double before = scale.scale();
  scale.AddFrame(1.0, 36.0, 12);  // not after the one before
  scale.AddFrame(0.5, 36.0, 12);  // older
  scale.AddFrame(2.0, std::nan(""), 12);
  scale.AddFrame(std::nan(""), 36.0, 12);
  scale.AddFrame(3.0, 0.0, 0);  // no usable marker
  EXPECT_DOUBLE_EQ(scale.scale(), before);
  std::string why;
  EXPECT_FALSE(ProcessNoiseScaleOptions({-1.0, 100.0, 0.0}).IsValid(&why));
  EXPECT_FALSE(ProcessNoiseScaleOptions({0.5, 0.5, 0.0}).IsValid(&why));
  EXPECT_NE(why.find("max_scale"), std::string::npos) << why;
  EXPECT_FALSE(ProcessNoiseScaleOptions({0.5, 100.0, -1.0}).IsValid(&why));
  EXPECT_NE(why.find("nis_deadband"), std::string::npos) << why;
}

// A jerk prior 100 times too stiff for a 2 Hz swing: with the scale the filter's gains open
// within the swing and its lag shrinks; at rest the scale comes back to 1. The first 0.25 s of
// the swing are left out of the comparison: the scale needs a few frames to rise, and
// there both filters lag alike. The scale follows each frame's NIS within 0.05 s, so it comes in
// bursts (one second into the swing it was anywhere from 1.2 to 38 over 40 noise seeds): the
// claim is on its mean over the swing, and it holds for each of five noise realisations.
TEST(ProcessNoiseScale, OpensAStiffPriorsGainsDuringASwingAndClosesThemAtRest) {
  const SwingMotion m;
  const double t_stop = m.t_start + m.periods * 2.0 * M_PI / m.omega;  // 4 s
  OtsImuEkfOptions stiff = BankOptions({});
  stiff.process_noise.time_constant_s = 0.0;
  stiff.acceleration_model = AccelerationModel::kStateWithJerkPrior;
  stiff.jerk_density = 0.5;
  OtsImuEkfOptions adaptive = stiff;
  adaptive.process_noise = {/*time_constant_s=*/0.05, /*max_scale=*/100.0, /*nis_deadband=*/0.5};
  struct Run {
    double rms_error_m = 0.0, mean_scale_in_swing = 0.0, scale_at_rest = 0.0;
  };
  auto run = [&](const OtsImuEkfOptions& o, uint64_t seed) {
    OtsImuEkf ekf(o);
    Run r;
    double sum_sq = 0.0;
    int n = 0;
    Feed(
        m, t_stop + 4.0, &ekf,
        [&](double t) {
          if (t >= m.t_start + 0.25 && t < t_stop) {
            sum_sq += (ekf.W_T_O().translation() - m.W_T_O(t).translation()).squaredNorm();
            r.mean_scale_in_swing += ekf.process_noise_scale();
            ++n;
          }
          if (std::abs(t - (t_stop + 4.0)) < 1e-9) r.scale_at_rest = ekf.process_noise_scale();
        },
        seed);
    r.rms_error_m = std::sqrt(sum_sq / n);
    r.mean_scale_in_swing /= n;
    return r;
  };
  // Measured over seeds 1-40: adaptive / stiff RMS 0.74-0.84 (1.10-1.21 against 1.38-1.49 mm),
  // the mean scale in the swing 4.7-12.1, 1.00 at rest.
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("noise seed " + std::to_string(seed));
    const Run s = run(stiff, seed), a = run(adaptive, seed);
    EXPECT_DOUBLE_EQ(s.mean_scale_in_swing, 1.0);
    EXPECT_GT(a.mean_scale_in_swing, 3.0);
    EXPECT_LT(a.scale_at_rest, 1.5);
    EXPECT_LT(a.rms_error_m, 0.85 * s.rms_error_m)
        << "stiff " << s.rms_error_m << " m, adaptive " << a.rms_error_m << " m";
  }
}

// With the IMU as the input and a motion the IMU measures exactly, the innovations match their
// covariance and the scale stays near 1: the adaptation does not open gains without a cause.
TEST(ProcessNoiseScale, StaysNearOneWhenTheModelFitsTheMotion) {
  const SwingMotion m;
  OtsImuEkfOptions o = BankOptions({});
  o.process_noise = {0.05, 100.0, 0.5};
  OtsImuEkf ekf(o);
  double largest = 0.0;
  Feed(m, 7.0, &ekf, [&](double) { largest = std::max(largest, ekf.process_noise_scale()); });
  EXPECT_LT(largest, 1.5);  // measured 1: the NIS never leaves the deadband
}

}  // namespace
}  // namespace mocomp
