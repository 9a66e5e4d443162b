#include "mocomp/core/adaptive_velocity_filter.h"

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace mocomp {
namespace {

constexpr double kDt = 1.0 / 3000.0;

// Gauss-Markov noise with a standard deviation and a correlation time, like the EKF's errors
// (mostly above 2 Hz).
class ColouredNoise {
 public:
  ColouredNoise(double sigma, double correlation_s, unsigned seed)
      : a_(std::exp(-kDt / correlation_s)), s_(sigma * std::sqrt(1.0 - a_ * a_)), rng_(seed) {}
  Eigen::Vector3d Next() {
    for (int i = 0; i < 3; ++i) x_[i] = a_ * x_[i] + s_ * normal_(rng_);
    return x_;
  }

 private:
  double a_, s_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
};

struct VelocityErrors {
  double filter_rms = 0.0, measured_rms = 0.0, filter_max = 0.0;
};

// Runs the filter on a motion given by its position and velocity, measured with EKF-like
// noise (0.2 mm, 9 mm/s); errors from score_from_s on.
VelocityErrors RunOnNoisyMotion(const std::function<Eigen::Vector3d(double)>& p,
                                const std::function<Eigen::Vector3d(double)>& v, double duration_s,
                                double score_from_s, AdaptiveVelocityFilter* filter) {
  ColouredNoise n_p(0.2e-3, 0.02, 1), n_v(9e-3 / std::sqrt(3.0), 0.02, 2);
  filter->Reset(p(0.0), v(0.0));
  double sf = 0.0, sm = 0.0;
  VelocityErrors e;
  int64_t n = 0;
  for (int64_t k = 1; k * kDt <= duration_s; ++k) {
    const double t = k * kDt;
    const Eigen::Vector3d v_m = v(t) + n_v.Next();
    const Eigen::Vector3d& v_f = filter->Step(kDt, p(t) + n_p.Next(), v_m);
    if (t < score_from_s) continue;
    const double ef = (v_f - v(t)).norm();
    sf += ef * ef;
    sm += (v_m - v(t)).squaredNorm();
    e.filter_max = std::max(e.filter_max, ef);
    ++n;
  }
  e.filter_rms = std::sqrt(sf / n);
  e.measured_rms = std::sqrt(sm / n);
  return e;
}

Eigen::Vector3d Sine(double amplitude_m, double f_hz, double t, int derivative) {
  const double w = 2.0 * M_PI * f_hz;
  const double s =
      derivative == 0 ? amplitude_m * std::sin(w * t) : amplitude_m * w * std::cos(w * t);
  return Eigen::Vector3d(s, 0.5 * s, -0.3 * s);
}

TEST(AdaptiveVelocityFilter, BeatsTheMeasuredVelocityOnBreathingMotion) {
  AdaptiveVelocityFilter filter;
  const VelocityErrors e =
      RunOnNoisyMotion([](double t) { return Sine(0.008, 0.25, t, 0); },
                       [](double t) { return Sine(0.008, 0.25, t, 1); }, 20.0, 5.0, &filter);
  std::printf("breathing: filter %.2f mm/s RMS, measured %.2f mm/s\n", 1e3 * e.filter_rms,
              1e3 * e.measured_rms);
  // The slow observers average the noise over many periods of it.
  EXPECT_LT(e.filter_rms, 0.5 * e.measured_rms);
  EXPECT_LT(filter.weights()[AdaptiveVelocityFilter::kNumCandidates - 1], 0.5);
}

TEST(AdaptiveVelocityFilter, IsNoWorseThanTheMeasuredVelocityOnFastMotion) {
  AdaptiveVelocityFilter filter;
  const VelocityErrors e =
      RunOnNoisyMotion([](double t) { return Sine(0.05, 1.2, t, 0); },
                       [](double t) { return Sine(0.05, 1.2, t, 1); }, 20.0, 5.0, &filter);
  std::printf("fast: filter %.2f mm/s RMS, measured %.2f mm/s\n", 1e3 * e.filter_rms,
              1e3 * e.measured_rms);
  // The measured velocity wins; 2 % for the blend's transitions between candidates.
  EXPECT_LT(e.filter_rms, 1.02 * e.measured_rms);
}

TEST(AdaptiveVelocityFilter, LetsGoOfTheSlowObserversWhenTheTargetStartsToMove) {
  // At rest for 5 s (the slowest observer wins), then 0.1 m/s along x within 0.2 s.
  const double t0 = 5.0, ramp = 0.2, speed = 0.1;
  auto v = [=](double t) {
    const double s = t < t0          ? 0.0
                     : t < t0 + ramp ? 0.5 * (1.0 - std::cos(M_PI * (t - t0) / ramp))
                                     : 1.0;
    return Eigen::Vector3d(speed * s, 0.0, 0.0);
  };
  auto p = [=](double t) {
    if (t < t0) return Eigen::Vector3d::Zero().eval();
    const double u = std::min(t - t0, ramp);
    double x = speed * 0.5 * (u - ramp / M_PI * std::sin(M_PI * u / ramp));
    if (t > t0 + ramp) x += speed * (t - t0 - ramp);
    return Eigen::Vector3d(x, 0.0, 0.0);
  };
  AdaptiveVelocityFilter filter;
  ColouredNoise n_p(0.2e-3, 0.02, 1), n_v(9e-3 / std::sqrt(3.0), 0.02, 2);
  filter.Reset(p(0.0), v(0.0));
  double first_max = 0.0, slowest_max = 0.0, slow_weight = 1.0, s2 = 0.0, m2 = 0.0;
  int64_t n = 0;
  for (int64_t k = 1; k * kDt <= t0 + 2.0; ++k) {
    const double t = k * kDt;
    const Eigen::Vector3d v_m = v(t) + n_v.Next();
    const double e = (filter.Step(kDt, p(t) + n_p.Next(), v_m) - v(t)).norm();
    if (t < t0) continue;
    if (t < t0 + 0.3) {
      first_max = std::max(first_max, e);
      slowest_max = std::max(slowest_max, (filter.observer_velocity(0) - v(t)).norm());
      slow_weight = filter.weights()[0] + filter.weights()[1] + filter.weights()[2];
    } else {
      s2 += e * e;
      m2 += (v_m - v(t)).squaredNorm();
      ++n;
    }
  }
  const double rms = std::sqrt(s2 / n), measured_rms = std::sqrt(m2 / n);
  std::printf(
      "start: first 0.3 s max %.1f mm/s (slowest observer %.1f), slow weight %.3f; "
      "then %.2f mm/s RMS, measured %.2f\n",
      1e3 * first_max, 1e3 * slowest_max, slow_weight, 1e3 * rms, 1e3 * measured_rms);
  // Within 0.3 s the observers below 2 Hz have no weight left; the transient costs a fraction
  // of what the slowest observer alone would, and afterwards the velocity is better than
  // the measured one again (constant speed: the observers have no lag).
  EXPECT_LT(slow_weight, 0.01);
  EXPECT_LT(first_max, 0.3 * slowest_max);
  EXPECT_LT(rms, measured_rms);
}

TEST(AdaptiveVelocityFilter, SkipsNonFiniteInput) {
  AdaptiveVelocityFilter filter;
  filter.Reset(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 0.0, 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d v =
      filter.Step(kDt, Eigen::Vector3d(nan, 0.0, 0.0), Eigen::Vector3d::Zero());
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(0.01, 0.0, 0.0)));
  EXPECT_TRUE(filter.Step(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).allFinite());
  EXPECT_TRUE(filter.Step(kDt, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).allFinite());
}

TEST(AdaptiveVelocityFilter, StaysBoundedAcrossLongAndIrregularSteps) {
  AdaptiveVelocityFilter filter;
  const Eigen::Vector3d v(0.05, 0.0, 0.0);
  filter.Reset(Eigen::Vector3d::Zero(), v);
  double t = 0.0, worst = 0.0;
  // Steps of 0.3 ms to 0.3 s (the loop stalls now and then), then a 2 s gap.
  for (int k = 0; k < 400; ++k) {
    const double dt = (k % 50 == 49) ? 0.3 : (k % 7 == 0 ? 0.02 : 1.0 / 3000.0);
    t += dt;
    const Eigen::Vector3d& out = filter.Step(dt, v * t, v);
    ASSERT_TRUE(out.allFinite());
    worst = std::max(worst, (out - v).norm());
  }
  std::printf("irregular steps: largest velocity error %.2f mm/s\n", 1e3 * worst);
  // The position is held across a step, so a 0.3 s step ends in a jump that the observers
  // see as a transient of the order of the speed; a single Euler step of 0.3 s with the 8 Hz
  // observer is unstable (46 m/s here without the substeps).
  EXPECT_LT(worst, 2.0 * v.norm());
  t += 2.0;
  EXPECT_LT((filter.Step(2.0, v * t, v) - v).norm(), 1e-12);
}

TEST(AdaptiveVelocityFilterOptions, RejectsUnorderedBandwidthsAndLongHorizons) {
  AdaptiveVelocityFilterOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.bandwidths_hz[2] = o.bandwidths_hz[1];
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(AdaptiveVelocityFilter{o}, std::invalid_argument);
  o = {};
  o.score_horizon_s = 200 * o.score_period_s;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace mocomp
