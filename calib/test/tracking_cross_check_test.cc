#include "mocomp/calib/tracking_cross_check.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::calib {
namespace {

struct Case {
  const char* name;
  int marker = -1;  // moved by 3 mm along axis in the EKF's geometry
  int axis = 0;
  double gyro_noise_scale = 1.0;  // of the EKF's gyro noise density
};

class CrossCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::TrackingScenario sc = sim::TrackingScenario::Default();
    sc.duration_s = 10.0;
    sc.phases = {{3.0, 5.0, {0, 1}}, {6.0, 7.5, {2}}, {8.0, 8.4, {}}};
    sc.seed = 4;
    session_ = new TrackingSession(sim::SimulateTrackingSession(sc));
    WindowedSmootherOptions o;
    smoother_ = new SmootherResult(SmoothSession(*session_, o));
  }
  static void TearDownTestSuite() {
    delete session_;
    delete smoother_;
  }

  static CrossCheckResult Run(const Case& c) {
    TrackingSession s = *session_;
    if (c.marker >= 0) s.filter.target.markers[c.marker][c.axis] += 3e-3;
    s.filter.imu.gyro_noise_density *= c.gyro_noise_scale;
    const CrossCheckResult r =
        CrossCheckEkf(ReplayTracking(s, TrackingMode::kTight), *smoother_, session_->filter.O_T_U);
    printf("%s: %s\n", c.name, r.message.c_str());
    return r;
  }

  static TrackingSession* session_;
  static SmootherResult* smoother_;
};

TrackingSession* CrossCheck::session_ = nullptr;
SmootherResult* CrossCheck::smoother_ = nullptr;

TEST_F(CrossCheck, StaysQuietOnACorrectEkf) {
  const CrossCheckResult r = Run({"correct"});
  EXPECT_FALSE(r.flagged);
  // Measured 0.9 % of the states (seeds 1, 4, 6, 7, 8: 0 to 1.1 %); 1 % are expected.
  EXPECT_LT(r.disagreeing_fraction, 0.03);
  // A consistent pair: the normalised difference has about its degrees of freedom as mean.
  EXPECT_GT(r.nd2_mean, 3.0);
  EXPECT_LT(r.nd2_mean, 9.0);
}

TEST_F(CrossCheck, FlagsAnEkfWithOneMarkerThreeMillimetresOff) {
  // Every marker along every axis: some offsets make the EKF wrong, others make its gate reject
  // the marker (the EKF stays accurate until that marker is the only one seen); both are found.
  for (int m = 0; m < 4; ++m) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_TRUE(Run({"marker off", m, a}).flagged) << "marker " << m << " axis " << a;
    }
  }
}

TEST_F(CrossCheck, FlagsAnEkfWithAGyroNoiseTenTimesTooSmall) {
  const CrossCheckResult r = Run({"gyro noise / 10", -1, 0, 0.1});
  EXPECT_TRUE(r.flagged);
  // It is the orientation that the EKF is too sure of (measured 149; correct EKF: 2.2).
  EXPECT_GT(r.nd2_orientation_mean, 30.0);
  EXPECT_LT(r.nd2_position_mean, 6.0);
}

TEST(CrossCheckOptions, InvalidOptionsAreRejected) {
  CrossCheckOptions o;
  o.probability = 1.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(CrossCheckEkf(TrackingEstimate{}, SmootherResult{}, Pose::Identity(), o),
               std::invalid_argument);
  EXPECT_THROW(CrossCheckEkf(TrackingEstimate{}, SmootherResult{}, Pose::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace mocomp::calib
