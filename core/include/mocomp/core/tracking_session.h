#ifndef MOCOMP_CORE_TRACKING_SESSION_H_
#define MOCOMP_CORE_TRACKING_SESSION_H_

#include <limits>
#include <string>
#include <vector>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp {

// A pose with its time stamp (s), as in a TUM trajectory.
struct StampedPose {
  double t_s = 0.0;
  Pose T = Pose::Identity();
};

// A recorded (or simulated) target-tracking session in memory: what a session folder holds
// (DESIGN.md section 5). `filter` carries the setup from config.yaml (marker geometry, O_T_U,
// W_g, the OTS's rate, latency and noise in filter.ots, IMU noise); `ots` holds the target's
// frames in receive order.
struct TrackingSession {
  OtsImuEkfOptions filter;
  std::vector<ImuSample> imu;
  std::vector<OtsFrame> ots;
  std::vector<StampedPose> truth_W_T_O;  // simulator only, empty for real data
};

// The pose of a stamped trajectory (a truth, a pose stream) at time t, interpolated on SE(3);
// false outside its time range and between two samples more than max_gap_s apart.
bool TruthAt(const std::vector<StampedPose>& truth, double t_s, Pose* W_T_O,
             double max_gap_s = std::numeric_limits<double>::infinity());

}  // namespace mocomp

#endif  // MOCOMP_CORE_TRACKING_SESSION_H_
