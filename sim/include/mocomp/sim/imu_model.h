#ifndef MOCOMP_SIM_IMU_MODEL_H_
#define MOCOMP_SIM_IMU_MODEL_H_

#include <cstdint>
#include <random>
#include <string>

#include "mocomp/core/imu_setup.h"
#include "mocomp/core/sensor_samples.h"
#include "mocomp/sim/target_motion.h"

namespace mocomp::sim {

// An IMU of datasheet class (DESIGN.md section 7; config.yaml key `imu`): white noise and bias
// random walks per sqrt(Hz), an initial bias drawn once.
struct ImuModelOptions : ImuSetup {
  // The biases at the start, drawn once per seed (the filter's ImuSetup does not know them).
  double initial_gyro_bias_sigma = 0.002;  // rad/s
  double initial_accel_bias_sigma = 0.02;  // m/s^2

  bool IsValid(std::string* why) const;
};

// Samples the IMU rigidly mounted at O_T_U on a moving target in a world with gravity W_g.
class ImuModel {
 public:
  ImuModel(const ImuModelOptions& options, const Pose& O_T_U, const Eigen::Vector3d& W_g,
           uint64_t seed);

  // The sample at t_s; calls must come in increasing time at the model's rate (the biases walk).
  ImuSample Sample(const TargetMotion& motion, double t_s);

  const Eigen::Vector3d& gyro_bias() const { return b_w_; }
  const Eigen::Vector3d& accel_bias() const { return b_a_; }

 private:
  ImuModelOptions options_;
  Pose O_T_U_;
  Eigen::Vector3d W_g_;
  std::mt19937_64 rng_;
  Eigen::Vector3d b_w_, b_a_;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_IMU_MODEL_H_
