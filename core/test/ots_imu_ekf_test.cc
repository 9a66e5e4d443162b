#include "mocomp/core/ots_imu_ekf.h"

#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "mocomp/core/latency_span.h"
#include "mocomp/core/random_vector.h"
#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

constexpr double kImuDt = 1.0 / 500.0;
const Eigen::Vector3d kG = testing::kTiltedGravity;

Vector21d BoxMinus(const EkfState& a, const EkfState& b) {  // a [-] b
  Vector21d d;
  d.segment<3>(0) = a.W_p_U - b.W_p_U;
  d.segment<3>(3) = LogSo3((b.W_q_U.conjugate() * a.W_q_U).toRotationMatrix());
  d.segment<3>(6) = a.W_v_U - b.W_v_U;
  d.segment<3>(9) = a.U_b_a - b.U_b_a;
  d.segment<3>(12) = a.U_b_w - b.U_b_w;
  d.segment<3>(15) = a.W_a_U - b.W_a_U;
  d.segment<3>(18) = a.W_j_U - b.W_j_U;
  return d;
}

EkfState SomeState() {
  EkfState x;
  x.W_p_U = {0.1, -0.2, 1.5};
  x.W_q_U = Eigen::Quaterniond(ExpSo3({0.4, -1.2, 0.7}));
  x.W_v_U = {0.3, 0.1, -0.2};
  x.U_b_a = {0.05, -0.02, 0.01};
  x.U_b_w = {0.003, 0.001, -0.002};
  x.W_a_U = {0.8, -0.4, 1.1};
  x.W_j_U = {-2.0, 0.5, 1.5};
  return x;
}

using Motion = testing::AnalyticMotion;
MarkerBody Target() { return testing::AnalyticTarget(); }

OtsImuEkfOptions Options(AccelerationModel model = AccelerationModel::kImuInput) {
  OtsImuEkfOptions o;
  o.acceleration_model = model;
  o.jerk_density = 10.0;  // Motion's jerk reaches 10 m/s^3
  o.snap_density = 70.0;  // and its snap 70 m/s^4
  o.target = Target();
  o.W_g = kG;
  o.ots.W_cameras = {{-0.25, 0, 0}, {0.25, 0, 0}};
  return o;
}

// With the process and marker noise matched to the innovations, as recordings are filtered.
OtsImuEkfOptions AdaptiveOptions(AccelerationModel model) {
  OtsImuEkfOptions o = Options(model);
  o.process_noise.time_constant_s = 0.05;
  return o;
}

OtsFrame Frame(const Motion& m, double t_phys, double latency, const std::vector<int>& visible,
               std::mt19937_64* rng = nullptr, double sigma = 0.0) {
  OtsFrame f;
  f.t_rx_s = t_phys + latency;
  std::normal_distribution<double> n(0.0, 1.0);
  const MarkerBody body = Target();
  for (int j : visible) {
    Eigen::Vector3d p = m.W_T_O(t_phys) * body.markers[j];
    if (rng) p += sigma * DrawVector<3>(n, *rng);
    f.Add({j, p, 1.0});
  }
  return f;
}

// Feeds IMU at 500 Hz and frames at 60 Hz (taken at t_phys, delivered latency later) from
// t0 to t1. `visible(t)` chooses the markers of each frame; their noise is sigma (m), the
// accelerometer's accel_sigma (m/s^2 per sample), both drawn from rng. after_step(t) is called
// after each IMU sample and the frames it delivered.
void Feed(OtsImuEkf* ekf, const Motion& m, double t0, double t1, double latency,
          const std::function<std::vector<int>(double)>& visible, std::mt19937_64* rng = nullptr,
          double sigma = 0.0, double accel_sigma = 0.0,
          const std::function<void(double)>& after_step = nullptr) {
  std::vector<OtsFrame> queue;
  std::normal_distribution<double> n(0.0, 1.0);
  const int n_imu = static_cast<int>(std::lround((t1 - t0) / kImuDt));
  double next_frame = std::ceil(t0 * 60.0) / 60.0;
  for (int k = 0; k <= n_imu; ++k) {
    const double t = t0 + k * kImuDt;
    while (next_frame <= t + 1e-12) {
      queue.push_back(Frame(m, next_frame, latency, visible(next_frame), rng, sigma));
      next_frame += 1.0 / 60.0;
    }
    ImuSample s = m.Imu(t);
    if (accel_sigma > 0.0) s.U_a += accel_sigma * DrawVector<3>(n, *rng);
    ekf->AddImu(s);
    while (!queue.empty() && queue.front().t_rx_s <= t + 1e-12) {
      ekf->AddOtsFrame(queue.front());
      queue.erase(queue.begin());
    }
    if (after_step) after_step(t);
  }
}

const auto kAll = [](double) { return std::vector<int>{0, 1, 2, 3}; };

// The number of error states a model estimates (the others' rows and columns are zero).
int EstimatedStates(AccelerationModel model) {
  switch (model) {
    case AccelerationModel::kImuInput:
      return 15;
    case AccelerationModel::kStateWithJerkPrior:
      return 18;
    default:
      return 21;
  }
}

// The filter tests run with all three acceleration models.
class OtsImuEkfWithModel : public ::testing::TestWithParam<AccelerationModel> {};

void ExpectPropagationJacobianMatchesFiniteDifferences(AccelerationModel model) {
  const EkfState x0 = SomeState();
  const Eigen::Vector3d w(0.5, -1.0, 2.0), a(1.0, 9.0, -2.0);
  const double dt = 0.01;
  EkfState x1;
  Matrix21d F;
  PropagateNominal(x0, w, a, dt, kG, model, &x1, &F);
  // The rows of the states a model does not estimate (the acceleration, an output with the IMU
  // as input; the jerk) are zero by definition.
  const int rows = EstimatedStates(model);
  const double h = 1e-7;
  for (int i = 0; i < 21; ++i) {
    EkfState xp, xm;
    PropagateNominal(BoxPlus(x0, h * Vector21d::Unit(i)), w, a, dt, kG, model, &xp);
    PropagateNominal(BoxPlus(x0, -h * Vector21d::Unit(i)), w, a, dt, kG, model, &xm);
    const Vector21d col = (BoxMinus(xp, x1) - BoxMinus(xm, x1)) / (2 * h);
    EXPECT_LT((col - F.col(i)).head(rows).norm(), 1e-7) << "column " << i << "\n"
                                                        << col.transpose() << "\n"
                                                        << F.col(i).transpose();
  }
  EXPECT_EQ(F.bottomRows(21 - rows).norm(), 0.0);
  if (model == AccelerationModel::kImuInput) {
    EXPECT_LT((x1.W_a_U - (x1.W_v_U - x0.W_v_U) / dt).norm(), 1e-12);
  }
}

TEST(OtsImuEkfModel, PropagationJacobianMatchesFiniteDifferencesWithImuInput) {
  ExpectPropagationJacobianMatchesFiniteDifferences(AccelerationModel::kImuInput);
}

TEST(OtsImuEkfModel, PropagationJacobianMatchesFiniteDifferencesWithAccelerationState) {
  ExpectPropagationJacobianMatchesFiniteDifferences(AccelerationModel::kStateWithJerkPrior);
}

TEST(OtsImuEkfModel, PropagationJacobianMatchesFiniteDifferencesWithJerkState) {
  ExpectPropagationJacobianMatchesFiniteDifferences(AccelerationModel::kStateWithSnapPrior);
}

// A 3-D measurement model z = h(x) against central differences of its error-state Jacobian.
using MeasurementModel =
    std::function<Eigen::Vector3d(const EkfState&, Eigen::Matrix<double, 3, 21>*)>;
void ExpectJacobianMatchesFiniteDifferences(const MeasurementModel& h, double tolerance) {
  const EkfState x = SomeState();
  Eigen::Matrix<double, 3, 21> J;
  h(x, &J);
  const double step = 1e-7;
  for (int i = 0; i < 21; ++i) {
    const Eigen::Vector3d zp = h(BoxPlus(x, step * Vector21d::Unit(i)), nullptr);
    const Eigen::Vector3d zm = h(BoxPlus(x, -step * Vector21d::Unit(i)), nullptr);
    EXPECT_LT(((zp - zm) / (2 * step) - J.col(i)).norm(), tolerance) << "column " << i;
  }
}

TEST(OtsImuEkfModel, SpecificForceJacobianMatchesFiniteDifferences) {
  ExpectJacobianMatchesFiniteDifferences(
      [](const EkfState& x, Eigen::Matrix<double, 3, 21>* J) {
        return PredictSpecificForce(x, kG, J);
      },
      1e-7);
  const EkfState x = SomeState();
  EXPECT_LT((PredictSpecificForce(x, kG) - (x.W_q_U.conjugate() * (x.W_a_U - kG) + x.U_b_a)).norm(),
            1e-12);
}

TEST(OtsImuEkfModel, MarkerJacobianMatchesFiniteDifferences) {
  const Eigen::Vector3d u(0.03, -0.05, 0.02);
  ExpectJacobianMatchesFiniteDifferences(
      [&u](const EkfState& x, Eigen::Matrix<double, 3, 21>* J) {
        return PredictMarkerPosition(x, u, J);
      },
      1e-8);
  const EkfState x = SomeState();
  EXPECT_LT((PredictMarkerPosition(x, u) - (x.W_p_U + x.W_q_U * u)).norm(), 1e-15);
}

// Frames delivered 30 ms late and replayed through the buffer give the filter that received
// each one at its physical time, to `covariance_rel_tol` relative to the covariance.
void ExpectDelayedUpdateMatchesInOrder(const OtsImuEkfOptions& options, double covariance_rel_tol) {
  const Motion m;
  OtsImuEkf delayed(options);
  OtsImuEkfOptions in_order_opt = options;
  in_order_opt.ots.latency_s = 0.0;
  OtsImuEkf in_order(in_order_opt);
  std::mt19937_64 rng1(5), rng2(5);
  // Frames stop 0.1 s before the end, so that both filters have received all of them.
  auto until = [](double t) { return t < 2.9 ? std::vector<int>{0, 1, 2, 3} : std::vector<int>{}; };
  Feed(&delayed, m, 0.0, 3.0, 0.030, until, &rng1, 2e-4);
  // The same frames, each arriving at its physical time: no buffer replay needed.
  Feed(&in_order, m, 0.0, 3.0, 0.0, until, &rng2, 2e-4);
  ASSERT_TRUE(delayed.initialised() && in_order.initialised());
  EXPECT_EQ(delayed.counters().frames_fused, in_order.counters().frames_fused);
  EXPECT_LT(BoxMinus(delayed.state(), in_order.state()).norm(), 1e-12);
  EXPECT_NEAR(delayed.process_noise_scale(), in_order.process_noise_scale(),
              1e-12 * in_order.process_noise_scale());
  EXPECT_LT((delayed.covariance() - in_order.covariance()).norm(),
            covariance_rel_tol * in_order.covariance().norm())
      << "|P| " << in_order.covariance().norm();
}

TEST_P(OtsImuEkfWithModel, DelayedUpdateMatchesInOrderFilter) {
  // Rounding only: relative to the covariance, whose jerk block is large (m^2/s^6). Measured
  // 1.1e-15 with the paper's model (5 machine epsilons, 1500 propagations split differently in
  // the two filters); the bound is 45 epsilons, rounding still.
  ExpectDelayedUpdateMatchesInOrder(Options(GetParam()), 1e-14);
}

TEST_P(OtsImuEkfWithModel, DelayedUpdateMatchesInOrderFilterWithAdaptiveProcessNoise) {
  const OtsImuEkfOptions o = AdaptiveOptions(GetParam());
  // The frames' 0.2 mm isotropic noise is twice the model's lateral 0.1 mm, so the markers'
  // factor climbs to 2.4 and every frame's factor feeds the next one's gains: the rounding of
  // the two orders of evaluation grows to 2e-14 of |P| with the paper's model, still rounding.
  ExpectDelayedUpdateMatchesInOrder(o, 1e-13);
}

TEST_P(OtsImuEkfWithModel, TracksExactDataWithLatencyCompensated) {
  const Motion m;
  OtsImuEkf ekf(Options(GetParam()));
  Feed(&ekf, m, 0.0, 5.0, 0.030, kAll);
  ASSERT_TRUE(ekf.initialised());
  // The output is at the newest IMU time, 30 ms after the newest frame's physical time.
  const double t = ekf.time_s();
  EXPECT_NEAR(t, 5.0, 1e-9);
  const PoseDistance d = Distance(ekf.W_T_O(), m.W_T_O(t));
  EXPECT_LT(d.translation_m, 2e-5);
  EXPECT_LT(d.rotation_rad, 1e-4);
  EXPECT_LT((ekf.state().W_v_U - m.Velocity(t)).norm(), 2e-3);
  EXPECT_EQ(ekf.counters().markers_gated, 0);
}

TEST_P(OtsImuEkfWithModel, ATrackerClockAheadOfTheImuIsANegativeLatency) {
  // Frames stamped 12 ms before they were taken (the OTS's clock runs ahead): each waits until
  // the IMU reaches its physical time, then it is fused there.
  const Motion m;
  OtsImuEkfOptions o = Options(GetParam());
  o.ots.latency_s = -0.012;
  std::string why;
  ASSERT_TRUE(o.IsValid(&why)) << why;
  OtsImuEkf ekf(o);
  Feed(&ekf, m, 0.0, 5.0, o.ots.latency_s, kAll);
  ASSERT_TRUE(ekf.initialised());
  const PoseDistance d = Distance(ekf.W_T_O(), m.W_T_O(ekf.time_s()));
  EXPECT_LT(d.translation_m, 2e-5);
  EXPECT_LT(d.rotation_rad, 1e-4);
  EXPECT_GT(ekf.counters().frames_fused, 290);  // 60 Hz for 5 s
  EXPECT_EQ(ekf.counters().frames_pending_dropped, 0);
}

TEST(OtsImuEkfOptions, TheBufferFollowsTheLatency) {
  OtsImuEkfOptions o = Options();
  o.ots.latency_s = 1.0;  // four times the default buffer_s
  std::string why;
  ASSERT_TRUE(o.IsValid(&why)) << why;
  EXPECT_DOUBLE_EQ(o.BufferSpan(), 1.0 + kLatencyMarginS);
  o.buffer_s = 2.0;  // a longer span asked for is kept
  EXPECT_DOUBLE_EQ(o.BufferSpan(), 2.0);
  o.buffer_s = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
}

void ExpectOneOrTwoMarkersConstrainTheState(const OtsImuEkfOptions& options) {
  const Motion m;
  std::mt19937_64 rng(9);
  auto run = [&](const std::vector<int>& later) {
    OtsImuEkf ekf(options);
    Feed(&ekf, m, 0.0, 3.0, 0.030, kAll, &rng, 2e-4);
    Feed(
        &ekf, m, 3.0 + kImuDt, 6.0, 0.030, [&](double) { return later; }, &rng, 2e-4);
    return std::make_pair(Distance(ekf.W_T_O(), m.W_T_O(ekf.time_s())).translation_m,
                          ekf.covariance().block<3, 3>(0, 0).trace());
  };
  const auto [err1, var1] = run({2});
  const auto [err2, var2] = run({0, 3});
  const auto [err0, var0] = run({});
  EXPECT_LT(err1, 0.5e-3);
  EXPECT_LT(err2, 0.5e-3);
  EXPECT_LT(var1, var0 / 10.0) << "one marker must constrain the position";
  EXPECT_LT(var2, var1);
}

TEST_P(OtsImuEkfWithModel, OneOrTwoMarkersStillConstrainTheState) {
  ExpectOneOrTwoMarkersConstrainTheState(Options(GetParam()));
}

TEST_P(OtsImuEkfWithModel, OneOrTwoMarkersStillConstrainTheStateWithAdaptiveNoise) {
  // The frames' noise (0.2 mm in every direction) is twice the model's lateral 0.1 mm: the
  // markers' factor takes it up, not the process noise's.
  ExpectOneOrTwoMarkersConstrainTheState(AdaptiveOptions(GetParam()));
}

TEST_P(OtsImuEkfWithModel, MarkersNoisierThanConfiguredRaiseTheMarkersFactorsNotTheMotions) {
  // 0.2 mm in every direction against the model's 0.1 mm across the line of sight and 0.3 mm
  // along it: 4 times the variance across, 0.44 times along. With the NIS alone the process
  // noise took this up, 10 to 90 times; with one factor on the markers' whole covariance, which
  // cannot match both directions, it still did on 3, 10 and 15 of 40 seeds (the three models;
  // its mean over 1-3 s up to 6.9, 37 and 62). Over seeds 1-40 now: the lateral factor 3.0-4.3,
  // the along one 1.00-1.03 (its floor), the motion's mean over 1-3 s at most 1.11.
  const Motion m;
  for (int seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    for (bool isotropic_model : {false, true}) {
      OtsImuEkfOptions o = AdaptiveOptions(GetParam());
      // The same noise against a model of its own shape (0.1 mm everywhere): both factors 4.
      if (isotropic_model) o.ots.noise_along_m = o.ots.noise_lateral_m;
      OtsImuEkf ekf(o);
      double sum = 0.0;
      int count = 0;
      Feed(&ekf, m, 0.0, 3.0, 0.030, kAll, &rng, 2e-4, 0.0, [&](double t) {
        if (t < 1.0) return;
        sum += ekf.process_noise_scale();
        ++count;
      });
      SCOPED_TRACE(::testing::Message() << "seed " << seed << ", isotropic " << isotropic_model);
      EXPECT_GT(ekf.marker_noise_scale_lateral(), 2.5);
      EXPECT_LT(ekf.marker_noise_scale_lateral(), 5.5);
      if (isotropic_model) {
        EXPECT_GT(ekf.marker_noise_scale_along(), 2.5);
        EXPECT_LT(ekf.marker_noise_scale_along(), 5.5);
      } else {
        EXPECT_LT(ekf.marker_noise_scale_along(), 1.2);
        EXPECT_LT(sum / count, 1.5);
      }
      EXPECT_LT(ekf.process_noise_scale(), 1.6);
    }
  }
  // With exact markers nothing moves.
  OtsImuEkf exact(AdaptiveOptions(GetParam()));
  Feed(&exact, m, 0.0, 3.0, 0.030, kAll);
  EXPECT_DOUBLE_EQ(exact.marker_noise_scale_lateral(), 1.0);
  EXPECT_DOUBLE_EQ(exact.marker_noise_scale_along(), 1.0);
  EXPECT_DOUBLE_EQ(exact.process_noise_scale(), 1.0);
}

TEST_P(OtsImuEkfWithModel, GatesAReflectionThatLooksLikeAMarker) {
  const Motion m;
  std::mt19937_64 rng(3);
  OtsImuEkf with_outlier(Options(GetParam())), without(Options(GetParam()));
  Feed(&with_outlier, m, 0.0, 2.0, 0.030, kAll);
  Feed(&without, m, 0.0, 2.0, 0.030, kAll);
  const double t_phys = with_outlier.time_s() - 0.01;
  OtsFrame good = Frame(m, t_phys, 0.030, {0, 1, 2});
  OtsFrame bad = good;
  Eigen::Vector3d reflection = m.W_T_O(t_phys) * Target().markers[3];
  reflection.x() += 0.020;
  bad.Add({3, reflection, 1.0});
  EXPECT_EQ(with_outlier.AddOtsFrame(bad), FrameResult::kFused);
  EXPECT_EQ(without.AddOtsFrame(good), FrameResult::kFused);
  EXPECT_EQ(with_outlier.counters().markers_gated, 1);
  EXPECT_LT(BoxMinus(with_outlier.state(), without.state()).norm(), 1e-15);
}

// The platform knocked 5 cm aside: the estimate is lost. Without the covariance's inflation,
// which would take the knock up once the coasting covariance spans it (the next test), 14 frames
// (0.23 s) are gated and the estimate coasts; the 15th restarts the filter.
void ExpectRestartAfterFifteenGatedFrames(OtsImuEkfOptions o) {
  const Motion m;
  Motion moved = m;
  moved.origin.x() += 0.05;
  o.max_covariance_inflation = 1.0;
  OtsImuEkf ekf(o);
  Feed(&ekf, m, 0.0, 2.0, 0.030, kAll);
  ASSERT_EQ(ekf.counters().reacquisitions, 0);
  const double scale_before = ekf.process_noise_scale();
  Feed(&ekf, moved, 2.0 + kImuDt, 2.23, 0.030, kAll);
  EXPECT_EQ(ekf.counters().reacquisitions, 0);
  EXPECT_EQ(ekf.counters().frames_inflated, 0);
  // A frame gated as a whole is not evidence of a wrong motion model.
  EXPECT_EQ(ekf.process_noise_scale(), scale_before);
  EXPECT_GT(Distance(ekf.W_T_O(), moved.W_T_O(ekf.time_s())).translation_m, 0.04);
  Feed(&ekf, moved, 2.23 + kImuDt, 4.0, 0.030, kAll);
  EXPECT_EQ(ekf.counters().reacquisitions, 1);
  EXPECT_LT(Distance(ekf.W_T_O(), moved.W_T_O(ekf.time_s())).translation_m, 1e-4);
}

TEST_P(OtsImuEkfWithModel, StartsAgainWhenEveryMarkerIsGatedForFifteenFrames) {
  ExpectRestartAfterFifteenGatedFrames(Options(GetParam()));
  // With reacquisition off too the filter stays lost.
  const Motion m;
  Motion moved = m;
  moved.origin.x() += 0.05;
  OtsImuEkfOptions never = Options(GetParam());
  never.max_covariance_inflation = 1.0;
  never.reacquire_after_frames = 0;
  OtsImuEkf lost(never);
  Feed(&lost, m, 0.0, 2.0, 0.030, kAll);
  Feed(&lost, moved, 2.0 + kImuDt, 4.0, 0.030, kAll);
  EXPECT_EQ(lost.counters().reacquisitions, 0);
  EXPECT_GT(Distance(lost.W_T_O(), moved.W_T_O(lost.time_s())).translation_m, 0.01);
}

TEST_P(OtsImuEkfWithModel, AdaptiveProcessNoiseGatesAWholeFrameJumpInsteadOfFollowingIt) {
  ExpectRestartAfterFifteenGatedFrames(AdaptiveOptions(GetParam()));
}

// What lost DIODEM's fast segments: an impact between two IMU samples leaves the state
// millimetres off while its covariance says tenths of one; gating the frames that would correct
// it let the error grow into a restart. Here the markers jump 5 mm with the IMU none the wiser.
TEST_P(OtsImuEkfWithModel, FusesTheFramesAfterAnImpactTheImuMissedByInflatingItsCovariance) {
  const Motion m;
  Motion moved = m;
  moved.origin += Eigen::Vector3d(0.004, -0.003, 0.0);
  auto run = [&](double max_inflation) {
    OtsImuEkfOptions o = Options(GetParam());
    o.max_covariance_inflation = max_inflation;
    OtsImuEkf ekf(o);
    Feed(&ekf, m, 0.0, 2.0, 0.030, kAll);
    Feed(&ekf, moved, 2.0 + kImuDt, 2.1, 0.030, kAll);  // 4 received since the impact
    return ekf;
  };
  const OtsImuEkf inflated = run(1e4);
  EXPECT_GE(inflated.counters().frames_inflated, 1);
  EXPECT_EQ(inflated.counters().markers_gated, 0);
  EXPECT_LT(Distance(inflated.W_T_O(), moved.W_T_O(inflated.time_s())).translation_m, 0.5e-3);
  // Without inflation every frame since the impact is gated and the estimate stays where it was.
  const OtsImuEkf gated = run(1.0);
  EXPECT_EQ(gated.counters().frames_inflated, 0);
  EXPECT_GE(gated.counters().markers_gated, 4 * 4);
  EXPECT_GT(Distance(gated.W_T_O(), moved.W_T_O(gated.time_s())).translation_m, 4e-3);
}

// One marker cannot outvote a reflection: a frame off once is gated, one off twice running is
// a state that is off and inflates.
TEST_P(OtsImuEkfWithModel, OneMarkerInflatesOnlyWhenItStaysOutsideTheGate) {
  const Motion m;
  const auto one = [](double) { return std::vector<int>{2}; };
  OtsImuEkf ekf(Options(GetParam()));
  Feed(&ekf, m, 0.0, 2.0, 0.030, kAll);
  Feed(&ekf, m, 2.0 + kImuDt, 2.5, 0.030, one);
  const double t_phys = ekf.time_s() - 0.01;
  OtsFrame reflection = Frame(m, t_phys, 0.030, {});
  reflection.Add({2, m.W_T_O(t_phys) * Target().markers[2] + Eigen::Vector3d(0.015, 0, 0), 1.0});
  EXPECT_EQ(ekf.AddOtsFrame(reflection), FrameResult::kNoUsableMarker);
  EXPECT_EQ(ekf.counters().frames_inflated, 0);
  Feed(&ekf, m, 2.5 + kImuDt, 3.0, 0.030, one);
  EXPECT_EQ(ekf.counters().markers_gated, 1);
  Motion moved = m;
  moved.origin.x() += 0.004;
  Feed(&ekf, moved, 3.0 + kImuDt, 3.2, 0.030, one);
  EXPECT_GE(ekf.counters().frames_inflated, 1);
  EXPECT_LT(Distance(ekf.W_T_O(), moved.W_T_O(ekf.time_s())).translation_m, 1e-3);
}

TEST_P(OtsImuEkfWithModel, BadInputIsCountedAndNeverFatal) {
  const Motion m;
  OtsImuEkf ekf(Options(GetParam()));
  Feed(&ekf, m, 0.0, 1.0, 0.030, kAll);
  ASSERT_TRUE(ekf.initialised());
  const EkfState before = ekf.state();
  ImuSample nan_imu = m.Imu(ekf.time_s() + kImuDt);
  nan_imu.U_a.x() = std::nan("");
  EXPECT_FALSE(ekf.AddImu(nan_imu));
  EXPECT_FALSE(ekf.AddImu(m.Imu(ekf.time_s() - kImuDt)));  // time going backwards
  EXPECT_FALSE(ekf.AddImu(m.Imu(ekf.time_s())));           // duplicated sample
  EXPECT_EQ(ekf.counters().imu_rejected, 3);
  EXPECT_LT(BoxMinus(ekf.state(), before).norm(), 1e-15);

  const double t_phys = ekf.time_s() - 0.02;
  OtsFrame f = Frame(m, t_phys, 0.030, {0, 1, 2, 3});
  EXPECT_EQ(ekf.AddOtsFrame(f), FrameResult::kFused);
  EXPECT_EQ(ekf.AddOtsFrame(f), FrameResult::kOutOfOrder);  // duplicated frame
  EXPECT_EQ(ekf.AddOtsFrame(Frame(m, t_phys - 0.01, 0.030, {0, 1})), FrameResult::kOutOfOrder);
  EXPECT_EQ(ekf.AddOtsFrame(Frame(m, t_phys - 5.0, 0.030, {0, 1})), FrameResult::kTooOld);
  OtsFrame empty;
  empty.t_rx_s = ekf.time_s() + 0.025;
  EXPECT_EQ(ekf.AddOtsFrame(empty), FrameResult::kNoUsableMarker);
  OtsFrame nan_frame = Frame(m, ekf.time_s() - 0.001, 0.030, {0, 1});
  nan_frame.markers[0].W_p.y() = std::nan("");
  nan_frame.markers[1].quality = 0.1;
  EXPECT_EQ(ekf.AddOtsFrame(nan_frame), FrameResult::kNoUsableMarker);
  OtsFrame nan_time = f;
  nan_time.t_rx_s = std::nan("");
  EXPECT_EQ(ekf.AddOtsFrame(nan_time), FrameResult::kNotFinite);
  EXPECT_EQ(ekf.counters().frames_out_of_order, 2);
  EXPECT_EQ(ekf.counters().frames_too_old, 1);
  EXPECT_EQ(ekf.counters().markers_dropped, 2);
  EXPECT_TRUE(ekf.state().W_p_U.allFinite());
  // And it keeps tracking.
  Feed(&ekf, m, ekf.time_s() + kImuDt, 2.0, 0.030, kAll);
  EXPECT_LT(Distance(ekf.W_T_O(), m.W_T_O(ekf.time_s())).translation_m, 1e-4);
}

TEST_P(OtsImuEkfWithModel, CovarianceStaysSymmetricPositiveDefinite) {
  const Motion m;
  std::mt19937_64 rng(21);
  OtsImuEkf ekf(Options(GetParam()));
  std::uniform_int_distribution<int> count(0, 4);
  auto random_subset = [&](double) {
    std::vector<int> v{0, 1, 2, 3};
    std::shuffle(v.begin(), v.end(), rng);
    v.resize(count(rng));
    return v;
  };
  for (int chunk = 0; chunk < 6; ++chunk) {
    Feed(&ekf, m, chunk * 10.0 + (chunk ? kImuDt : 0.0), (chunk + 1) * 10.0, 0.030,
         chunk == 0 ? std::function<std::vector<int>(double)>(kAll) : random_subset, &rng, 2e-4);
    // The rows and columns of the states the model does not estimate are zero.
    const int n = EstimatedStates(GetParam());
    const Eigen::MatrixXd P = ekf.covariance().topLeftCorner(n, n);
    EXPECT_LT((P - P.transpose()).norm(), 1e-15 * P.norm());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "after " << (chunk + 1) * 10 << " s";
  }
  EXPECT_LT(Distance(ekf.W_T_O(), m.W_T_O(ekf.time_s())).translation_m, 1e-3);
}

// Breathing-like motion (10 mm at 0.25 Hz along x, no rotation) seen by the design's sensors:
// 2 mg/sqrt(Hz) accelerometer noise, 0.2 mm marker noise at 60 Hz, 30 ms latency. The
// RMS position error of the latency-compensated output over the last 8 of 12 s.
double SmoothMotionRmsError(AccelerationModel model) {
  OtsImuEkfOptions o = Options(model);
  o.jerk_density = 0.1;  // the motion's jerk is 0.1 m/s^3 at most
  o.snap_density = 0.1;  // and its snap 0.06 m/s^4
  o.ots.noise_lateral_m = o.ots.noise_along_m = 2e-4;
  o.ots.W_cameras.clear();
  OtsImuEkf ekf(o);
  Motion m;
  m.w_body.setZero();
  m.amp = {0.01, 0.0, 0.0};
  m.freq = {0.25, 1.0, 1.0};
  std::mt19937_64 rng(17);
  double sum_sq = 0.0;
  int count = 0;
  Feed(&ekf, m, 0.0, 12.0, 0.030, kAll, &rng, 2e-4, o.imu.accel_noise_density / std::sqrt(kImuDt),
       [&](double t) {
         if (t < 4.0) return;
         sum_sq += (ekf.W_T_O().translation() - m.W_T_O(t).translation()).squaredNorm();
         ++count;
       });
  return std::sqrt(sum_sq / count);
}

TEST(OtsImuEkf, AccelerationStateFiltersTheAccelerometerNoiseOfSmoothMotion) {
  const double input = SmoothMotionRmsError(AccelerationModel::kImuInput);
  const double state = SmoothMotionRmsError(AccelerationModel::kStateWithJerkPrior);
  // The 1-D study (scripts/studies/accel_state_1d.py) gives a third less on such motion.
  EXPECT_LT(state, 0.8 * input) << "input " << input << " m, state " << state << " m";
  EXPECT_LT(input, 1e-3);
}

TEST(OtsImuEkf, JerkStateFiltersSmoothMotionBetterStill) {
  const double acceleration = SmoothMotionRmsError(AccelerationModel::kStateWithJerkPrior);
  const double jerk = SmoothMotionRmsError(AccelerationModel::kStateWithSnapPrior);
  // Measured 0.151 against 0.213 mm; a white-snap prior suits a sine better than white jerk.
  EXPECT_LT(jerk, 0.85 * acceleration) << "acceleration " << acceleration << " m, jerk " << jerk;
}

INSTANTIATE_TEST_SUITE_P(AccelerationModels, OtsImuEkfWithModel,
                         ::testing::Values(AccelerationModel::kImuInput,
                                           AccelerationModel::kStateWithJerkPrior,
                                           AccelerationModel::kStateWithSnapPrior),
                         [](const ::testing::TestParamInfo<AccelerationModel>& param) {
                           switch (param.param) {
                             case AccelerationModel::kImuInput:
                               return std::string("ImuInput");
                             case AccelerationModel::kStateWithJerkPrior:
                               return std::string("AccelerationState");
                             default:
                               return std::string("JerkState");
                           }
                         });

}  // namespace
}  // namespace mocomp
