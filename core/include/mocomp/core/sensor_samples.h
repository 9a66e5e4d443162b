#ifndef MOCOMP_CORE_SENSOR_SAMPLES_H_
#define MOCOMP_CORE_SENSOR_SAMPLES_H_

#include <array>

#include <Eigen/Core>

#include "mocomp/core/point_set_fit.h"

namespace mocomp {

// One IMU sample (paper eq. 14), taken at t_s: the angular rate and the specific force, both
// in the IMU frame U. The specific force is what an accelerometer reads: U_a = U_R_W (W_a - W_g).
struct ImuSample {
  double t_s = 0.0;
  Eigen::Vector3d U_w = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector3d U_a = Eigen::Vector3d::Zero();  // m/s^2
};

// The markers of one body in one OTS frame, received at t_rx_s (the OTS stamps frames when they
// arrive; the physical time is t_rx_s - latency, paper eq. 7). Fixed capacity, so that a frame
// can be passed through real-time code without allocating.
struct OtsFrame {
  static constexpr int kMaxMarkers = 16;
  double t_rx_s = 0.0;
  int num_markers = 0;
  std::array<MarkerObservation, kMaxMarkers> markers;

  // Appends a marker; false (nothing stored) when the frame is full.
  bool Add(const MarkerObservation& m) {
    if (num_markers >= kMaxMarkers) return false;
    markers[num_markers++] = m;
    return true;
  }
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_SENSOR_SAMPLES_H_
