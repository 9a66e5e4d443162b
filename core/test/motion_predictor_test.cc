#include "mocomp/core/motion_predictor.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mocomp/core/random_vector.h"

namespace mocomp {
namespace {

// Breathing-like: a 0.25 Hz cycle with its second harmonic, 10 Hz samples, in metres.
std::vector<Eigen::Vector3d> Breathing(int n, double dt_s) {
  std::vector<Eigen::Vector3d> p(n);
  for (int k = 0; k < n; ++k) {
    const double w = 2.0 * M_PI * 0.25 * k * dt_s;
    p[k] = 1e-3 * Eigen::Vector3d(5.0 * std::sin(w) + 1.0 * std::sin(2.0 * w + 0.3),
                                  2.0 * std::cos(w), -1.0 * std::sin(w + 0.5));
  }
  return p;
}

MotionPredictorOptions With(PredictionMethod method, double horizon_s) {
  MotionPredictorOptions o;
  o.method = method;
  o.horizon_s = horizon_s;
  return o;
}

const PredictionMethod kAll[] = {PredictionMethod::kHold, PredictionMethod::kConstantVelocity,
                                 PredictionMethod::kNlms, PredictionMethod::kRls,
                                 PredictionMethod::kBlend,  PredictionMethod::kAnalog,
                                 PredictionMethod::kRlsAnalog};

TEST(MotionPredictor, APredictionDependsOnlyOnTheSamplesUpToItsTime) {
  const double dt = 0.1;
  const std::vector<Eigen::Vector3d> p = Breathing(600, dt);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 2e-3);
  for (PredictionMethod method : kAll) {
    for (int cut : {50, 300}) {
      MotionPredictor a(With(method, 0.2)), b(With(method, 0.2));
      for (int k = 0; k < 600; ++k) {
        Eigen::Vector3d q = p[k];
        if (k > cut) q += DrawVector<3>(noise, rng);  // the future
        a.Add(k * dt, p[k]);
        b.Add(k * dt, q);
        // Bit for bit up to the cut; the perturbation shows after it.
        if (k <= cut) {
          ASSERT_EQ(a.Predict(), b.Predict()) << PredictionMethodName(method) << k;
        }
      }
      EXPECT_NE(a.Predict(), b.Predict()) << PredictionMethodName(method);
    }
  }
}

TEST(MotionPredictor, RlsPredictsAPeriodicMotionFarBetterThanHolding) {
  const double dt = 0.1, horizon = 0.2;
  const std::vector<Eigen::Vector3d> p = Breathing(1200, dt);
  for (PredictionMethod method : {PredictionMethod::kRls, PredictionMethod::kBlend}) {
    MotionPredictor rls(With(method, horizon)), hold(With(PredictionMethod::kHold, horizon));
    double e_rls = 0.0, e_hold = 0.0;
    for (int k = 0; k + 2 < 1200; ++k) {
      rls.Add(k * dt, p[k]);
      hold.Add(k * dt, p[k]);
      if (k < 600) continue;  // learning
      e_rls += (rls.Predict() - p[k + 2]).squaredNorm();
      e_hold += (hold.Predict() - p[k + 2]).squaredNorm();
    }
    // Two harmonics are an exactly predictable linear recursion: all but a small share of
    // holding's squared error goes (measured 0.1 %, RLS and blend alike).
    EXPECT_LT(e_rls, 0.01 * e_hold) << PredictionMethodName(method);
  }
}

// Axes that move together, each sample with its own noise (0.1 mm per axis): regressing each
// axis on the steps of all three averages the noise the per-axis regression predicts from.
TEST(MotionPredictor, RlsAcrossTheAxesBeatsRlsPerAxisOnNoisyBreathing) {
  const double dt = 0.1, horizon = 0.2;
  const std::vector<Eigen::Vector3d> p = Breathing(1500, dt);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-4);
  std::vector<Eigen::Vector3d> q(p.size());
  for (size_t k = 0; k < p.size(); ++k) q[k] = p[k] + DrawVector<3>(noise, rng);
  double e[2] = {0.0, 0.0};
  for (bool cross : {false, true}) {
    MotionPredictorOptions o = With(PredictionMethod::kRls, horizon);
    o.rls_cross_axis = cross;
    MotionPredictor rls(o);
    for (int k = 0; k + 2 < 1500; ++k) {
      rls.Add(k * dt, q[k]);
      if (k >= 500) e[cross] += (rls.Predict() - p[k + 2]).squaredNorm();  // against the truth
    }
  }
  printf("RMS against the noise-free motion: per axis %.4f mm, across the axes %.4f mm\n",
         1e3 * std::sqrt(e[0] / 998), 1e3 * std::sqrt(e[1] / 998));
  EXPECT_LT(e[1], 0.5 * e[0]);  // measured 0.30 (0.18 against 0.33 mm RMS)
}

// Lujan's breathing model, z = -b cos^6(pi t / T): a long pause at the end of the exhale and a
// sharp inhale, many harmonics; each cycle a little longer or shorter and larger or smaller, and
// 0.1 mm of noise per sample. A linear regression of 12 steps cannot follow its shape; the
// analogues have seen the same stretch of shape before. (On the real traces the mean of the two
// is better than either; on this clean a shape the analogues alone are.)
TEST(MotionPredictor, AnaloguesFollowNonSinusoidalBreathingBetterThanRls) {
  const double dt = 0.1, horizon = 0.2;
  const int n = 2400, ahead = 2;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1e-4);
  std::uniform_real_distribution<double> cycle(0.9, 1.1);
  std::vector<Eigen::Vector3d> p(n), q(n);
  double phase = 0.0, period_s = 4.0, amplitude = 1.0;
  for (int k = 0; k < n; ++k) {
    phase += dt / period_s;
    if (phase >= 1.0) {  // a new cycle
      phase -= 1.0;
      period_s = 4.0 * cycle(rng);
      amplitude = cycle(rng);
    }
    const double c = std::pow(std::cos(M_PI * phase), 6);
    p[k] = -1e-3 * amplitude * Eigen::Vector3d(8.0 * c, 2.0 * c, 1.0 * c);
    q[k] = p[k] + DrawVector<3>(noise, rng);
  }
  const PredictionMethod methods[] = {PredictionMethod::kRls, PredictionMethod::kAnalog,
                                      PredictionMethod::kRlsAnalog};
  double e[3] = {0.0, 0.0, 0.0};
  for (int m = 0; m < 3; ++m) {
    MotionPredictor predictor(With(methods[m], horizon));
    for (int k = 0; k + ahead < n; ++k) {
      predictor.Add(k * dt, q[k]);
      if (k >= n / 2) e[m] += (predictor.Predict() - p[k + ahead]).squaredNorm();
    }
  }
  const double count = n - n / 2 - ahead;
  printf("RMS against the noise-free motion: RLS %.4f mm, analogues %.4f mm, both %.4f mm\n",
         1e3 * std::sqrt(e[0] / count), 1e3 * std::sqrt(e[1] / count),
         1e3 * std::sqrt(e[2] / count));
  EXPECT_LT(e[1], 0.7 * e[0]);  // measured 0.48 (0.306 against 0.443 mm)
  EXPECT_LT(e[2], 0.8 * e[0]);  // measured 0.58 (0.337 mm)
}

// A tracker's 60 Hz frames, 0.1 mm of noise each: the steps between neighbouring frames are
// mostly noise, and 12 of them see only 0.2 s of the cycle; steps six frames apart see 1.2 s.
TEST(MotionPredictor, StridedStepsPredictAFastSampledMotionBetter) {
  const double dt = 1.0 / 60.0;
  const int n = 60 * 90, ahead = 4;  // 0.067 s: the OTS latency and the command's delay
  const std::vector<Eigen::Vector3d> p = Breathing(n, dt);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1e-4);
  std::vector<Eigen::Vector3d> q(p.size());
  for (size_t k = 0; k < p.size(); ++k) q[k] = p[k] + DrawVector<3>(noise, rng);
  double e[2] = {0.0, 0.0};
  for (int strided : {0, 1}) {
    MotionPredictorOptions o = With(PredictionMethod::kRls, ahead * dt);
    o.stride = strided ? 6 : 1;
    MotionPredictor rls(o);
    for (int k = 0; k + ahead < n; ++k) {
      rls.Add(k * dt, q[k]);
      if (k >= n / 3) e[strided] += (rls.Predict() - p[k + ahead]).squaredNorm();
    }
  }
  printf("RMS against the noise-free motion: steps of one frame %.4f mm, of six %.4f mm\n",
         1e3 * std::sqrt(e[0] / (n - n / 3 - ahead)), 1e3 * std::sqrt(e[1] / (n - n / 3 - ahead)));
  EXPECT_LT(e[1], 0.8 * e[0]);  // measured 0.67 (0.120 against 0.146 mm)
}

// kBlend weighs RLS against the alternative it is given: with the least-squares weight an
// alternative that knows the future takes the whole weight, though the samples it is scored on
// are noisy (the ratio of the two squared errors is pulled towards 1/2 by the noise both see
// alike: 0.35 here).
TEST(MotionPredictor, TheBlendGivesTheWeightToTheBetterOfRlsAndTheAlternative) {
  const double dt = 0.1, horizon = 0.2;
  const std::vector<Eigen::Vector3d> p = Breathing(800, dt);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 3e-4);
  MotionPredictorOptions o = With(PredictionMethod::kBlend, horizon);
  o.blend_least_squares = true;
  MotionPredictor knows(o), holds(o), ratio(With(PredictionMethod::kBlend, horizon));
  double mean_weight_knows = 0.0, mean_weight_holds = 0.0, mean_weight_ratio = 0.0;
  for (int k = 0; k + 2 < 800; ++k) {
    const Eigen::Vector3d q = p[k] + DrawVector<3>(noise, rng);
    knows.Add(k * dt, q, &p[k + 2]);  // the truth at k * dt + horizon
    holds.Add(k * dt, q, &p[k]);      // the last noise-free position
    ratio.Add(k * dt, q, &p[k + 2]);
    if (k < 300) continue;
    mean_weight_knows += knows.rls_weight() / 498;
    mean_weight_holds += holds.rls_weight() / 498;
    mean_weight_ratio += ratio.rls_weight() / 498;
  }
  printf("RLS's mean weight against the truth %.3f (by the error ratio %.3f), against holding "
         "%.3f\n", mean_weight_knows, mean_weight_ratio, mean_weight_holds);
  EXPECT_GT(mean_weight_ratio, 0.2);
  EXPECT_LT(mean_weight_knows, 0.1);
  EXPECT_GT(mean_weight_holds, 0.75);  // measured 0.85: the faster fit, noisier, is the smaller
  EXPECT_LT((knows.Predict() - p[799]).norm(), 2e-4);
}

// The first scores are a handful of errors: the blend holds until it has one time constant
// (2 s) of them. The first prediction RLS makes (from 12 steps: 1.2 s) is scored 0.2 s later.
TEST(MotionPredictor, TheBlendGivesRlsNoWeightBeforeOneTimeConstantOfScores) {
  const double dt = 0.1;
  const std::vector<Eigen::Vector3d> p = Breathing(100, dt);
  MotionPredictor blend(With(PredictionMethod::kBlend, 0.2));
  for (int k = 0; k < 100; ++k) {
    blend.Add(k * dt, p[k]);
    if (k * dt < 1.2 + 0.2 + 2.0 - 1e-9) {
      ASSERT_EQ(blend.rls_weight(), 0.0) << k;
    }
  }
  EXPECT_GT(blend.rls_weight(), 0.9);
}

TEST(MotionPredictor, ConstantVelocityExtrapolatesARampExactly) {
  MotionPredictor cv(With(PredictionMethod::kConstantVelocity, 0.05));
  const Eigen::Vector3d v(0.01, -0.02, 0.005);  // m/s
  for (int k = 0; k < 5; ++k) cv.Add(0.1 * k, v * 0.1 * k);
  EXPECT_LT((cv.Predict() - v * 0.45).norm(), 1e-15);
}

TEST(MotionPredictor, ABadSampleIsRefusedAndChangesNothing) {
  MotionPredictor p(With(PredictionMethod::kRls, 0.1));
  for (int k = 0; k < 40; ++k) p.Add(0.1 * k, Breathing(40, 0.1)[k]);
  const Eigen::Vector3d before = p.Predict();
  EXPECT_FALSE(p.Add(std::nan(""), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(p.Add(4.0, Eigen::Vector3d(std::nan(""), 0.0, 0.0)));
  EXPECT_FALSE(p.Add(3.9, Eigen::Vector3d::Zero()));  // the last sample was at 3.9 s
  EXPECT_EQ(p.Predict(), before);
  EXPECT_EQ(p.samples(), 40);
}

TEST(MotionPredictorOptions, RejectsWhatCannotWork) {
  MotionPredictorOptions o;
  o.order = 0;
  EXPECT_FALSE(o.IsValid(nullptr));
  o = MotionPredictorOptions();
  o.horizon_s = -0.1;
  EXPECT_FALSE(o.IsValid(nullptr));
  o = MotionPredictorOptions();
  o.rls_forgetting = 1.1;
  EXPECT_THROW(MotionPredictor{o}, std::invalid_argument);
  o = MotionPredictorOptions();
  o.stride = 17;  // 12 x 17 steps: beyond the samples kept
  EXPECT_FALSE(o.IsValid(nullptr));
}

}  // namespace
}  // namespace mocomp
