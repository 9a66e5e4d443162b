#include "mocomp/sim/imu_model.h"

#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/random_vector.h"

namespace mocomp::sim {

bool ImuModelOptions::IsValid(std::string* why) const {
  if (!ImuSetup::IsValid(why)) return false;
  if (!(initial_gyro_bias_sigma >= 0.0 && initial_accel_bias_sigma >= 0.0)) {
    if (why) *why = "the initial bias sigmas must be >= 0";
    return false;
  }
  return true;
}

ImuModel::ImuModel(const ImuModelOptions& options, const Pose& O_T_U, const Eigen::Vector3d& W_g,
                   uint64_t seed)
    : options_(options), O_T_U_(O_T_U), W_g_(W_g), rng_(seed) {
  ThrowUnlessValid(options_, "ImuModelOptions");
  std::normal_distribution<double> n(0.0, 1.0);
  b_w_ = options_.initial_gyro_bias_sigma * DrawVector<3>(n, rng_);
  b_a_ = options_.initial_accel_bias_sigma * DrawVector<3>(n, rng_);
}

ImuSample ImuModel::Sample(const TargetMotion& motion, double t_s) {
  std::normal_distribution<double> n(0.0, 1.0);
  auto noise = [&]() { return DrawVector<3>(n, rng_); };
  const double dt = 1.0 / options_.rate_hz;
  // Discrete white noise of a density sigma at rate f: sigma * sqrt(f); walks: sigma sqrt(dt).
  const double sqrt_rate = std::sqrt(options_.rate_hz);
  b_w_ += options_.gyro_bias_walk * std::sqrt(dt) * noise();
  b_a_ += options_.accel_bias_walk * std::sqrt(dt) * noise();
  const Pose W_T_U = motion.W_T_O(t_s) * O_T_U_;
  ImuSample s;
  s.t_s = t_s;
  s.U_w =
      motion.AngularRate(t_s, O_T_U_) + b_w_ + options_.gyro_noise_density * sqrt_rate * noise();
  // eq. (14): the specific force in U.
  s.U_a = W_T_U.linear().transpose() * (motion.Acceleration(t_s, O_T_U_) - W_g_) + b_a_ +
          options_.accel_noise_density * sqrt_rate * noise();
  return s;
}

}  // namespace mocomp::sim
