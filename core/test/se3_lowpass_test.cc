#include "mocomp/core/se3_lowpass.h"

#include <cmath>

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

}  // namespace
}  // namespace mocomp
