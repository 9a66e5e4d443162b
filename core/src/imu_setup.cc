#include "mocomp/core/imu_setup.h"

namespace mocomp {

bool ImuSetup::IsValid(std::string* why) const {
  if (!(rate_hz > 0.0 && gyro_noise_density >= 0.0 && accel_noise_density >= 0.0 &&
        gyro_bias_walk >= 0.0 && accel_bias_walk >= 0.0)) {
    if (why) *why = "rate_hz must be positive and the noise values >= 0";
    return false;
  }
  return true;
}

}  // namespace mocomp
