#include "mocomp/calib/target_calibration.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp/sim/tracking_experiment.h"
#include "mocomp_testing.h"

namespace mocomp::calib {
namespace {

using testing::PoseError;

// 12 s of the hand-held target, all markers seen, and a setup that is wrong in every part the
// calibration estimates.
struct Case {
  TrackingSession session;  // with the wrong setup
  OtsImuEkfOptions truth;   // the simulator's
};

Case MakeCase(uint64_t seed, double duration_s = 12.0, double noise_scale = 1.0,
              double imu_noise_scale = 1.0) {
  sim::TrackingScenario sc = sim::TrackingScenario::Default();
  sc.duration_s = duration_s;
  sc.phases.clear();
  sc.seed = seed;
  sc.ots.centroid_noise_px *= noise_scale;
  sc.imu.gyro_noise_density *= noise_scale * imu_noise_scale;
  sc.imu.accel_noise_density *= noise_scale * imu_noise_scale;
  Case c;
  c.session = sim::SimulateTrackingSession(sc);
  c.truth = c.session.filter;
  OtsImuEkfOptions& f = c.session.filter;
  f.O_T_U = f.O_T_U * MakePose({0.01, -0.005, 0.008}, {0.05, -0.03, 0.08});  // 1.4 cm, 5.5 deg
  f.W_g = ExpSo3({0.03, -0.02, 0.0}) * f.W_g;                                // 2 deg
  f.ots.latency_s = 0.015;                                                   // true 0.030
  return c;
}

// Each estimate within 3 of its own sigmas (per component) of the truth.
void ExpectWithinSigmas(const Eigen::VectorXd& error, const Eigen::VectorXd& sigma,
                        const char* what) {
  for (Eigen::Index k = 0; k < error.size(); ++k) {
    EXPECT_LT(std::abs(error[k]), 3.0 * sigma[k]) << what << " component " << k;
  }
}

// The solve and the covariance's sigmas; the bootstrap has its own tests below.
TargetCalibrationOptions WithoutBootstrap() {
  TargetCalibrationOptions o;
  o.bootstrap_replicates = 0;
  return o;
}

TEST(TargetCalibration, RecoversImuPoseGravityAndLatencyFromAWrongSetup) {
  const Case c = MakeCase(1);
  const TargetCalibrationSummary s = CalibrateTarget(c.session, WithoutBootstrap());
  EXPECT_EQ(s.sigma_method, "covariance");
  ASSERT_TRUE(s.converged) << s.message;
  // O_T_U: translation in O and the rotation error (a small rotation vector).
  const Vector6d e = PoseError(s.O_T_U, c.truth.O_T_U);
  const PoseDistance d = Distance(s.O_T_U, c.truth.O_T_U);
  printf(
      "O_T_U off by %.2f mm, %.3f deg (sigma %.2f, %.2f, %.2f mm; %.3f, %.3f, %.3f deg); W_g "
      "off by %.3f deg; latency %.2f +- %.2f ms (true 30); %d outliers; marker RMS %.3f mm\n",
      1e3 * d.translation_m, d.rotation_rad * 180 / M_PI, 1e3 * s.sigma_O_T_U[0],
      1e3 * s.sigma_O_T_U[1], 1e3 * s.sigma_O_T_U[2], s.sigma_O_T_U[3] * 180 / M_PI,
      s.sigma_O_T_U[4] * 180 / M_PI, s.sigma_O_T_U[5] * 180 / M_PI,
      std::acos(s.W_g.normalized().dot(c.truth.W_g.normalized())) * 180 / M_PI, 1e3 * s.latency_s,
      1e3 * s.sigma_latency_s, s.markers_gated, 1e3 * s.marker_rms_m);
  // The setup was off by 1.4 cm and 5.5 deg, gravity by 2 deg, the latency by 15 ms.
  ExpectWithinSigmas(e, s.sigma_O_T_U, "O_T_U");
  EXPECT_LT(d.rotation_rad, 0.5 * M_PI / 180);
  ExpectWithinSigmas(s.W_g - c.truth.W_g, s.sigma_W_g, "W_g");
  EXPECT_NEAR(s.latency_s, c.truth.ots.latency_s, 3.0 * s.sigma_latency_s);
  EXPECT_LT(s.sigma_latency_s, 1e-3);
  // The residuals are the tracker's noise (0.10 / 0.10 / 0.29 mm per axis) once the
  // reflections (0.2 % of the markers) are gated out.
  EXPECT_LT(s.marker_rms_m, 0.35e-3);
  EXPECT_GT(s.markers_gated, 0);
}

TEST(TargetCalibration, TheGateIsSetAgainAtTheLatencyFound) {
  // With a quiet IMU (its white noise at a tenth) hundreds of markers disagree with the start's
  // latency, 15 ms off. Gated there and kept out of the search, they pulled the latency towards
  // the start: 1.82 ms early with 593 gated, where a start at the true latency gives 0.31 ms and
  // 7 gated. Gated again at the latency found, the result is the true start's.
  const Case c = MakeCase(1, 12.0, 1.0, 0.1);
  const TargetCalibrationSummary s = CalibrateTarget(c.session, WithoutBootstrap());
  ASSERT_TRUE(s.converged) << s.message;
  printf("latency %.3f ms off (sigma %.3f); %d markers gated\n",
         1e3 * (s.latency_s - c.truth.ots.latency_s), 1e3 * s.sigma_latency_s, s.markers_gated);
  // Measured 0.32 ms early and 8 gated (0.2 % of the markers are simulated reflections).
  EXPECT_LT(s.markers_gated, 30);
  EXPECT_NEAR(s.latency_s, c.truth.ots.latency_s, 0.6e-3);
}

TEST(TargetCalibration, EstimatesAnUnknownMarkerGeometry) {
  Case c = MakeCase(2);
  c.session.filter.ots.latency_s = c.truth.ots.latency_s;
  // A start geometry 2 mm off per marker.
  for (Eigen::Vector3d& m : c.session.filter.target.markers)
    m += Eigen::Vector3d(2e-3, -1e-3, 1.5e-3);
  TargetCalibrationOptions o = WithoutBootstrap();
  o.estimate_geometry = true;
  o.estimate_latency = false;
  const TargetCalibrationSummary s = CalibrateTarget(c.session, o);
  ASSERT_TRUE(s.converged) << s.message;
  // The truth in the frame the calibration uses: O' from markers 0, 1, 2.
  const std::vector<Eigen::Vector3d>& t = c.truth.target.markers;
  Eigen::Vector3d x = (t[1] - t[0]).normalized(), z = x.cross(t[2] - t[0]).normalized();
  Pose O_T_Op = Pose::Identity();
  O_T_Op.linear() << x, z.cross(x), z;
  O_T_Op.translation() = t[0];
  const Pose Op_T_O = Inverse(O_T_Op);
  for (size_t k = 0; k < t.size(); ++k) {
    const Eigen::Vector3d err = s.target.markers[k] - Op_T_O * t[k];
    printf("marker %zu: off by [%.3f %.3f %.3f] mm, sigma [%.3f %.3f %.3f] mm\n", k, 1e3 * err.x(),
           1e3 * err.y(), 1e3 * err.z(), 1e3 * s.sigma_markers_m[k].x(),
           1e3 * s.sigma_markers_m[k].y(), 1e3 * s.sigma_markers_m[k].z());
    // The frame's own definition makes some coordinates exact (sigma 0): allow round-off.
    ExpectWithinSigmas(err, s.sigma_markers_m[k].array() + 1e-9, "marker");
  }
  const Pose Op_T_U = Op_T_O * c.truth.O_T_U;
  const PoseDistance d = Distance(s.O_T_U, Op_T_U);
  printf("O'_T_U off by %.2f mm, %.3f deg\n", 1e3 * d.translation_m, d.rotation_rad * 180 / M_PI);
  ExpectWithinSigmas(PoseError(s.O_T_U, Op_T_U), s.sigma_O_T_U, "O_T_U");
}

std::string Text(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out << std::setprecision(3) << v.transpose();
  return out.str();
}

// The bootstrap's sigma over the covariance's, per component of O_T_U, W_g and the latency.
Eigen::VectorXd SigmaRatios(const TargetCalibrationSummary& s) {
  Eigen::VectorXd r(10);
  r.head<6>() = s.sigma_O_T_U.cwiseQuotient(s.covariance_sigma_O_T_U);
  r.segment<3>(6) = s.sigma_W_g.cwiseQuotient(s.covariance_sigma_W_g);
  r[9] = s.sigma_latency_s / s.curvature_sigma_latency_s;
  return r;
}

TEST(TargetCalibration, TheBootstrapAgreesWithTheCovarianceWhereTheProblemIsLinear) {
  // A tenth of the noise: the problem is linear over its errors, so the replicates' spread must
  // be the covariance's (the check that the bootstrap's noise is the densities' and not more).
  Case c = MakeCase(4, 6.0, 0.1);
  TargetCalibrationOptions o;
  o.bootstrap_replicates = 10;
  const TargetCalibrationSummary s = CalibrateTarget(c.session, o);
  ASSERT_TRUE(s.converged) << s.message;
  ASSERT_EQ(s.sigma_method, "bootstrap");
  EXPECT_EQ(s.bootstrap_replicates, 10);
  const Eigen::VectorXd r = SigmaRatios(s);
  printf("bootstrap / covariance sigma, 0.1 x noise: %s\n", Text(r).c_str());
  // A sigma from 10 replicates is within +-22 % (one sd) of its value: each ratio within a
  // factor of 2 (3 sd), their geometric mean within 20 %.
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    EXPECT_GT(r[k], 0.5) << k;
    EXPECT_LT(r[k], 2.0) << k;
  }
  EXPECT_NEAR(r.array().log().mean(), 0.0, std::log(1.2));
}

TEST(TargetCalibration, TheBootstrapWidensTheLeverArmsSigmaAtTheSimulatedNoise) {
  Case c = MakeCase(4, 6.0);
  TargetCalibrationOptions o;
  o.bootstrap_replicates = 10;
  const TargetCalibrationSummary s = CalibrateTarget(c.session, o);
  ASSERT_TRUE(s.converged) << s.message;
  const Eigen::VectorXd r = SigmaRatios(s);
  printf("bootstrap / covariance sigma, nominal noise: %s\n", Text(r).c_str());
  // The covariance misses the problem's curvature in the lever arm (on this 6 s session; over
  // 100 seeds of 12 s both kinds of sigma cover their errors, docs/calibration.md): the
  // replicates spread wider.
  EXPECT_GT(r.head<3>().array().log().mean(), std::log(1.2));
}

TEST(TargetCalibration, TheBootstrapSigmasCoverTheirErrorsOverSeeds) {
  // The coverage study's first three seeds (build/bench/calibration_coverage_study: over its 100
  // seeds 70-73 % and 95-96 % of the errors fall inside 1 and 2 sigma), ten values a seed:
  // O_T_U's translation and rotation, gravity and the latency.
  int n = 0, inside1 = 0, inside2 = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Case c = MakeCase(seed);
    const TargetCalibrationSummary s = CalibrateTarget(c.session);
    ASSERT_TRUE(s.converged) << s.message;
    ASSERT_EQ(s.sigma_method, "bootstrap");
    Eigen::VectorXd e(10), sigma(10);
    e.head<6>() = PoseError(s.O_T_U, c.truth.O_T_U);
    e.segment<3>(6) = s.W_g - c.truth.W_g;
    e[9] = s.latency_s - c.truth.ots.latency_s;
    sigma << s.sigma_O_T_U, s.sigma_W_g, s.sigma_latency_s;
    const Eigen::ArrayXd z = e.cwiseAbs().cwiseQuotient(sigma).array();
    printf("seed %d: errors over sigmas %s\n", static_cast<int>(seed), Text(z.matrix()).c_str());
    n += static_cast<int>(z.size());
    inside1 += static_cast<int>((z < 1.0).count());
    inside2 += static_cast<int>((z < 2.0).count());
  }
  printf("inside 1 / 2 sigma: %d / %d of %d\n", inside1, inside2, n);
  // 30 values: one binomial sigma is 8.5 points at 68 % and 4 at 95 %. Sigmas half the true
  // spread would put about 38 and 68 % inside, twice it 95 and 100 %. Measured 70.0 / 86.7 %.
  EXPECT_GT(inside1, 0.45 * n);
  EXPECT_LT(inside1, 0.9 * n);
  EXPECT_GE(inside2, 0.8 * n);
}

TEST(TargetCalibration, TheBootstrapIsReproducibleAndFollowsItsSeed) {
  Case c = MakeCase(5, 3.0);
  c.session.filter.ots.latency_s = c.truth.ots.latency_s;
  TargetCalibrationOptions o;
  o.estimate_latency = false;  // the linear test above covers the latency's replicates
  o.bootstrap_replicates = 2;
  const TargetCalibrationSummary a = CalibrateTarget(c.session, o);
  const TargetCalibrationSummary b = CalibrateTarget(c.session, o);
  ASSERT_EQ(a.sigma_method, "bootstrap");
  EXPECT_EQ(a.sigma_O_T_U, b.sigma_O_T_U);
  EXPECT_EQ(a.sigma_W_g, b.sigma_W_g);
  EXPECT_TRUE(std::isnan(a.sigma_latency_s));  // the latency was not estimated
  o.bootstrap_seed = 2;
  const TargetCalibrationSummary other = CalibrateTarget(c.session, o);
  EXPECT_NE(other.sigma_O_T_U, a.sigma_O_T_U);
}

TEST(TargetCalibration, TooFewFramesIsAClearError) {
  Case c = MakeCase(3);
  c.session.ots.resize(5);
  EXPECT_THROW(CalibrateTarget(c.session), std::invalid_argument);
  TargetCalibrationOptions o;
  std::string why;
  for (int bad : {-1, 1}) {  // one replicate has no spread
    o.bootstrap_replicates = bad;
    EXPECT_FALSE(o.IsValid(&why)) << bad;
    EXPECT_NE(why.find("bootstrap_replicates"), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace mocomp::calib
