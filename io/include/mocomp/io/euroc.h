#ifndef MOCOMP_IO_EUROC_H_
#define MOCOMP_IO_EUROC_H_

#include <cmath>
#include <string>

#include "mocomp/core/tracking_session.h"

namespace mocomp::io {

struct EurocConversionOptions {
  // The Vicon pose of the marker body becomes three virtual markers this far from its origin
  // along its axes (m), with this per-marker noise (1 sigma, m, isotropic).
  double virtual_marker_offset_m = 0.1;
  double marker_noise_m = 1e-3;
  // sensor.yaml's noise is the IMU's at rest; on the flying MAV (vibration) the filter needs
  // more: on V2_03 1x gates 5 % of the markers and restarts 33 times, 10x none.
  double imu_noise_scale = 10.0;
  double latency_s = 0.0;
  // The Vicon stamps of V2_03 are about 0.2 s off the IMU's clock and vicon0/sensor.yaml's
  // extrinsic is off by about 3.6 deg and 1.5 cm (measured against EuRoC's own ground truth).
  // When true and the ground truth is there, the time offset (searched within +-0.5 s: the
  // one that makes the Vicon origin stand still in the ground truth's IMU frame) and O_T_U are
  // taken from it; the filter still sees only the IMU and the Vicon markers.
  bool align_to_ground_truth = true;
};

// What the alignment found (NaN offset when it was not done).
struct EurocAlignment {
  double vicon_time_offset_s = std::nan("");  // add to the Vicon stamps
  double position_scatter_m = std::nan("");   // RMS scatter of U_p_O after the alignment
  double rotation_spread_rad = std::nan("");  // median scatter of U_R_O after the alignment
  Pose U_T_O = Pose::Identity();
};

// Reads an EuRoC sequence folder (imu0/, vicon0/ with sensor.yaml and data.csv, and, when
// present, state_groundtruth_estimate0/) into a session: the IMU frame is U (EuRoC's body
// frame S = B), the Vicon marker body is O with O_T_U from vicon0/sensor.yaml, gravity along -z
// of the Vicon world, the ground-truth IMU poses give truth W_T_O. EuRoC quaternions are w
// first. Malformed files throw std::invalid_argument with the file and line.
TrackingSession ReadEuroc(const std::string& dir, const EurocConversionOptions& options = {},
                          EurocAlignment* alignment = nullptr);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_EUROC_H_
