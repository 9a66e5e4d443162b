#include "mocomp/core/se3_lowpass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

TEST(Se3LowPass, ReachesOneMinusOneOverEAfterOneTimeConstant) {
  const double f_c = 0.5, dt = 1.0 / 3000.0;
  const double tau = 1.0 / (2.0 * M_PI * f_c);
  Vector6d xi;
  xi << 0.002, -0.001, 0.0005, 0.01, 0.0, -0.02;
  const Pose Z = ExpSe3(xi);
  Se3LowPass lp;
  const int steps = static_cast<int>(std::lround(tau / dt));
  for (int k = 0; k < steps; ++k) lp.Step(Z, f_c, dt);
  // Along the geodesic the filter is exactly first order: Log(X) = (1 - e^-t/tau) xi.
  const double expected = 1.0 - std::exp(-steps * dt / tau);
  EXPECT_NEAR(expected, 1.0 - std::exp(-1.0), 1e-3);
  EXPECT_NEAR((LogSe3(lp.value()) - expected * xi).norm(), 0.0, 1e-12);
}

TEST(Se3LowPass, TimeConstantDoesNotDependOnTheStep) {
  const Pose Z = ExpSe3((Vector6d() << 0.01, 0, 0, 0, 0.1, 0).finished());
  Se3LowPass fast, slow;
  for (int k = 0; k < 3000; ++k) fast.Step(Z, 0.5, 1.0 / 3000.0);
  for (int k = 0; k < 60; ++k) slow.Step(Z, 0.5, 1.0 / 60.0);
  EXPECT_NEAR((LogSe3(fast.value()) - LogSe3(slow.value())).norm(), 0.0, 1e-12);
}

TEST(LowPassAlpha, MatchesTheClosedForm) {
  EXPECT_DOUBLE_EQ(LowPassAlpha(0.5, 0.01), 1.0 - std::exp(-2.0 * M_PI * 0.5 * 0.01));
  EXPECT_DOUBLE_EQ(LowPassAlpha(0.0, 0.01), 0.0);
}

// A ramp of 10 mm/s along x through one or two poles for 4 Hz: after the transient both lag
// by 1 / (2 pi 4 Hz) = 39.8 ms; at an input step the single pole's velocity jumps, the pair's
// does not.
TEST(Se3LowPassCascade, TwoPolesDelayARampLikeOneWithoutAVelocityStep) {
  const double f_c = 4.0, dt = 1.0 / 3000.0, speed = 0.01;
  auto run = [&](int poles, double* lag_s, double* velocity_jump_mps) {
    Se3LowPassCascade lp(poles);
    double x_prev = 0.0, v_prev = 0.0;
    *velocity_jump_mps = 0.0;
    for (int k = 1; k <= 3000; ++k) {
      const double t = k * dt;
      const double z = speed * t + (k >= 2500 ? 1e-4 : 0.0);  // a 0.1 mm step at 0.833 s
      const double x = lp.Step(Pose(Eigen::Translation3d(z, 0, 0)), f_c, dt).translation().x();
      const double v = (x - x_prev) / dt;
      if (k == 2499) *lag_s = t - x / speed;
      if (k >= 2499) *velocity_jump_mps = std::max(*velocity_jump_mps, std::abs(v - v_prev));
      x_prev = x;
      v_prev = v;
    }
  };
  double lag1, lag2, jump1, jump2;
  run(1, &lag1, &jump1);
  run(2, &lag2, &jump2);
  const double tau = 1.0 / (2.0 * M_PI * f_c);
  EXPECT_NEAR(lag1, tau, 0.02 * tau);
  EXPECT_NEAR(lag2, tau, 0.02 * tau);
  // One pole: alpha * 0.1 mm / dt = 2.5 mm/s; two poles: alpha^2 of that.
  EXPECT_GT(jump1, 2e-3);
  EXPECT_LT(jump2, 0.1 * jump1);
  EXPECT_THROW(Se3LowPassCascade(3), std::invalid_argument);
}

}  // namespace
}  // namespace mocomp
