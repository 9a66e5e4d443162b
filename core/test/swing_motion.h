// A target at rest that starts to swing, fed to an OtsImuEkf: the motion change that the
// EKF's adaptive parts (the motion bank, the process noise's scale) must follow.

#ifndef MOCOMP_CORE_TEST_SWING_MOTION_H_
#define MOCOMP_CORE_TEST_SWING_MOTION_H_

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/random_vector.h"
#include "mocomp_testing.h"

namespace mocomp::testing {

inline constexpr double kImuDt = 1.0 / 500.0, kFrameDt = 1.0 / 60.0, kLatency = 0.03;
inline const Eigen::Vector3d kG = kTiltedGravity;

// A target at rest that starts a 2 Hz swing of 5 cm at t_start (its acceleration jumps from 0
// to 7.9 m/s^2 and its jerk reaches 99 m/s^3) and comes to rest again after `periods` swings,
// without rotating. Position and velocity are continuous, the acceleration is not: the motion
// changes at once.
struct SwingMotion {
  double t_start = 2.0;
  int periods = 4;
  double amplitude_m = 0.05, omega = 2.0 * M_PI * 2.0;
  Eigen::Vector3d origin{0.1, 0.2, 1.6}, axis = Eigen::Vector3d(1.0, 0.5, -0.3).normalized();

  bool Moving(double t) const { return t >= t_start && t < t_start + periods * 2.0 * M_PI / omega; }
  Pose W_T_O(double t) const {
    Pose T = Pose::Identity();
    const double s = Moving(t) ? amplitude_m * (1.0 - std::cos(omega * (t - t_start))) : 0.0;
    T.translation() = origin + s * axis;
    return T;
  }
  ImuSample Imu(double t) const {
    const double a = Moving(t) ? amplitude_m * omega * omega * std::cos(omega * (t - t_start)) : 0;
    return {t, Eigen::Vector3d::Zero(), a * axis - kG};
  }
};

inline OtsImuEkfOptions BankOptions(const std::vector<MotionPrior>& bank) {
  OtsImuEkfOptions o;
  o.motion_bank = bank;
  o.target = AnalyticTarget();
  o.W_g = kG;
  o.ots.latency_s = kLatency;
  return o;
}

// Feeds the motion at 500 Hz IMU and 60 Hz frames (0.1 mm marker noise, 0.02 m/s^2 accelerometer
// noise, drawn from `seed`) from 0 to t1, calling step(t) after each IMU sample; frames captured
// in [gap_start_s, gap_end_s) are not sent.
template <class Step>
void Feed(const SwingMotion& m, double t1, OtsImuEkf* ekf, Step step, uint64_t seed = 7,
          double gap_start_s = 0.0, double gap_end_s = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const MarkerBody body = AnalyticTarget();
  std::vector<OtsFrame> queue;
  double next_frame = 0.0;
  for (int k = 0; k * kImuDt <= t1; ++k) {
    const double t = k * kImuDt;
    while (next_frame <= t + 1e-12) {
      OtsFrame f;
      f.t_rx_s = next_frame + kLatency;
      for (int j = 0; j < 4; ++j) {
        f.Add({j, m.W_T_O(next_frame) * body.markers[j] + 1e-4 * DrawVector<3>(n, rng), 1.0});
      }
      if (next_frame < gap_start_s || next_frame >= gap_end_s) queue.push_back(f);
      next_frame += kFrameDt;
    }
    ImuSample s = m.Imu(t);
    s.U_a += 0.02 * DrawVector<3>(n, rng);
    ekf->AddImu(s);
    while (!queue.empty() && queue.front().t_rx_s <= t + 1e-12) {
      ekf->AddOtsFrame(queue.front());
      queue.erase(queue.begin());
    }
    step(t);
  }
}

}  // namespace mocomp::testing

#endif  // MOCOMP_CORE_TEST_SWING_MOTION_H_
