#ifndef MOCOMP_IO_DIODEM_H_
#define MOCOMP_IO_DIODEM_H_

#include <string>

#include "mocomp/core/imu_setup.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::io {

struct DiodemConversionOptions {
  int segment = 1;  // the cluster seg1..seg5 (4 markers and the IMU fixed to it)
  // The OMC's per-marker noise (1 sigma, m, isotropic: the camera positions are not known).
  double marker_noise_m = 0.5e-3;
  // The IMU (a MEMS unit): noise densities and bias walks, SI per sqrt(Hz), given to the session's
  // filter whole; its rate is the recording's (40 Hz), which the reader sets.
  ImuSetup imu = MemsImu();
  // The markers' time offset against the IMU (s): the streams share a start but differ by some
  // milliseconds per recording; `mocomp calibrate --target-session` estimates it.
  double latency_s = 0.0;

  static ImuSetup MemsImu() {
    ImuSetup s;
    s.gyro_noise_density = 2e-3;
    s.accel_noise_density = 3e-2;
    s.gyro_bias_walk = 1e-4;
    s.accel_bias_walk = 1e-3;
    return s;
  }
};

struct DiodemInfo {
  int imu_samples = 0;
  int frames = 0;                // with at least one marker
  int markers_missing = 0;       // NaN (occluded)
  int markers_interpolated = 0;  // straight-line filled by the tracker: left out
};

// Reads DIODEM as prepared in the RING supplement (shared/data/real/diodem_ring): omc.csv
// (30 Hz, seg{k}_marker{1..4}_{x,y,z} in m, empty when occluded) and imu_rigid.csv (40 Hz,
// seg{k}_{acc,gyr}_{x,y,z}), no time stamps: sample n is at n / rate. One segment becomes a
// session: markers that the tracker filled by straight-line interpolation (second difference
// exactly zero) are left out, the marker geometry is the median of the cluster in the frame of
// its first three markers, O_T_U starts at the identity and gravity is -z (the tracker's world
// is z up); `mocomp calibrate --target-session` estimates O_T_U, the geometry, gravity and the
// offset. Malformed files throw std::invalid_argument with the file and line.
TrackingSession ReadDiodem(const std::string& omc_csv, const std::string& imu_csv,
                           const DiodemConversionOptions& options = {}, DiodemInfo* info = nullptr);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_DIODEM_H_
