#ifndef MOCOMP_CORE_IMU_SETUP_H_
#define MOCOMP_CORE_IMU_SETUP_H_

#include <string>

namespace mocomp {

// The IMU as the estimators see it (DESIGN.md section 7, a session's `imu:` section): its rate
// and the white-noise densities and bias random walks of its gyroscope and accelerometer. Held
// whole by the EKF (OtsImuEkfOptions::imu) and by the simulator's IMU model, which derives from
// it, so that the noise a session simulates is the noise its filter models, copied in one piece.
struct ImuSetup {
  double rate_hz = 500.0;               // sizes the EKF's buffer; the accelerometer's bandwidth
  double gyro_noise_density = 8.7e-4;   // rad/s/sqrt(Hz) (0.05 deg/s/sqrt(Hz))
  double accel_noise_density = 2.0e-2;  // m/s^2/sqrt(Hz) (2 mg/sqrt(Hz))
  double gyro_bias_walk = 3.5e-5;       // rad/s^2/sqrt(Hz)
  double accel_bias_walk = 2.0e-4;      // m/s^3/sqrt(Hz)

  // The rate positive, the densities and walks >= 0 (a filter needs its densities positive).
  bool IsValid(std::string* why) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", &rate_hz);
    a->Visit("gyro_noise_density", &gyro_noise_density);
    a->Visit("accel_noise_density", &accel_noise_density);
    a->Visit("gyro_bias_walk", &gyro_bias_walk);
    a->Visit("accel_bias_walk", &accel_bias_walk);
  }
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_IMU_SETUP_H_
