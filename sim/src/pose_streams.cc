#include "mocomp/sim/pose_streams.h"

#include <cmath>
#include <random>

#include "mocomp/core/se3.h"

namespace mocomp::sim {
namespace {

Pose HandAt(double t) {
  Vector6d xi;
  xi << 0.1 * std::sin(0.7 * t), 0.08 * std::cos(0.5 * t), 0.05 * std::sin(1.1 * t),
      0.6 * std::sin(0.9 * t + 0.3) + 0.15 * std::sin(4.1 * t),
      0.5 * std::sin(0.4 * t) + 0.1 * std::sin(5.3 * t + 1.0),
      0.7 * std::cos(0.6 * t) + 0.12 * std::cos(3.7 * t);
  return MakePose({0.5, 0.0, 0.6}) * ExpSe3(xi);
}

}  // namespace

PoseStreams SimulatePoseStreams(double offset_s, double noise_m, double noise_rad, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  auto noisy = [&](const Pose& T) {
    Vector6d e;
    for (int k = 0; k < 3; ++k) e[k] = noise_m * n(rng);
    for (int k = 3; k < 6; ++k) e[k] = noise_rad * n(rng);
    return T * ExpSe3(e);
  };
  PoseStreams s;
  s.X = MakePose({0.05, -0.02, 0.1}, {0.1, 0.2, -0.3});
  s.Z = MakePose({0.3, 0.4, 1.2}, {1.0, -0.5, 0.2});
  for (double t = 0.0; t < 40.0; t += 1.0 / 50) s.B.push_back({t, noisy(HandAt(t))});
  for (double t = 0.013; t < 40.0; t += 1.0 / 30) {
    s.A.push_back({t, noisy(s.Z * HandAt(t + offset_s) * Inverse(s.X))});
  }
  return s;
}

}  // namespace mocomp::sim
