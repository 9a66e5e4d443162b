#include "mocomp/sim/target_motion.h"

#include <cmath>
#include <random>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp::sim {

Eigen::Vector3d TargetMotion::AngularRate(double t, const Pose& O_T_X, double h) const {
  const Eigen::Matrix3d R0 = (W_T_O(t - h) * O_T_X).linear();
  const Eigen::Matrix3d R1 = (W_T_O(t + h) * O_T_X).linear();
  return LogSo3(R0.transpose() * R1) / (2.0 * h);
}

Eigen::Vector3d TargetMotion::Velocity(double t, const Pose& O_T_X, double h) const {
  return ((W_T_O(t + h) * O_T_X).translation() - (W_T_O(t - h) * O_T_X).translation()) / (2.0 * h);
}

Eigen::Vector3d TargetMotion::Acceleration(double t, const Pose& O_T_X, double h) const {
  const Eigen::Vector3d p0 = (W_T_O(t - h) * O_T_X).translation();
  const Eigen::Vector3d p1 = (W_T_O(t) * O_T_X).translation();
  const Eigen::Vector3d p2 = (W_T_O(t + h) * O_T_X).translation();
  return (p2 - 2.0 * p1 + p0) / (h * h);
}

bool HandHeldMotionOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(translation_amplitude_m.allFinite() && (translation_amplitude_m.array() >= 0.0).all() &&
        rotation_amplitude_rad.allFinite() && (rotation_amplitude_rad.array() >= 0.0).all())) {
    return fail("amplitudes must be finite and not negative");
  }
  if (!(min_frequency_hz > 0.0 && max_frequency_hz >= min_frequency_hz &&
        std::isfinite(max_frequency_hz))) {
    return fail("0 < min_frequency_hz <= max_frequency_hz required");
  }
  if (sines_per_axis < 1) return fail("sines_per_axis must be at least 1");
  if (!(start_s >= 0.0 && ramp_s >= 0.0)) return fail("start_s and ramp_s must not be negative");
  return true;
}

HandHeldMotion::HandHeldMotion(const HandHeldMotionOptions& o) : options_(o) {
  ThrowUnlessValid(o, "HandHeldMotionOptions");
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int axis = 0; axis < 6; ++axis) {
    const double total =
        axis < 3 ? o.translation_amplitude_m[axis] : o.rotation_amplitude_rad[axis - 3];
    // Random weights that sum to the amplitude, so the peak stays within it.
    std::vector<double> w(o.sines_per_axis);
    double sum = 0.0;
    for (double& x : w) sum += (x = 0.3 + u(rng));
    for (int k = 0; k < o.sines_per_axis; ++k) {
      const double f = o.min_frequency_hz + (o.max_frequency_hz - o.min_frequency_hz) * u(rng);
      sines_[axis].push_back({total * w[k] / sum, 2.0 * M_PI * f, 2.0 * M_PI * u(rng)});
    }
  }
}

double HandHeldMotion::Eval(int axis, double t) const {
  double v = 0.0;
  // Each sine starts at zero displacement so that the motion begins at W_T_O0.
  for (const Sine& s : sines_[axis])
    v += s.amplitude * (std::sin(s.omega * t + s.phase) - std::sin(s.phase));
  return v;
}

Pose HandHeldMotion::W_T_O(double t_s) const {
  const double t = t_s - options_.start_s;
  // Without a ramp the sines run at all times: a rest before start_s would end in a velocity
  // step, an acceleration spike in the IMU's samples.
  if (t <= 0.0 && options_.ramp_s > 0.0) return options_.W_T_O0;
  double fade = 1.0;
  if (options_.ramp_s > 0.0 && t < options_.ramp_s) {
    const double x = t / options_.ramp_s;
    fade = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
  }
  Vector6d xi;
  for (int axis = 0; axis < 6; ++axis) xi[axis] = fade * Eval(axis, t);
  Pose T = options_.W_T_O0;
  T.translation() += xi.head<3>();
  T.linear() = T.linear() * ExpSo3(xi.tail<3>());
  return T;
}

Pose BreathingMotion::W_T_O(double t) const {
  // cos^4 shape: at rest (exhaled) most of the period, a quick inhale.
  const double c = std::cos(M_PI * t / options_.period_s);
  const double s = 1.0 - c * c * c * c;
  Pose T = options_.W_T_O0;
  T.translation() += options_.amplitude_m * s * options_.W_direction.normalized();
  T.linear() = T.linear() * ExpSo3(Eigen::Vector3d(options_.rotation_amplitude_rad * s, 0, 0));
  return T;
}

}  // namespace mocomp::sim
