#ifndef MOCOMP_CORE_TRACKING_REPLAY_H_
#define MOCOMP_CORE_TRACKING_REPLAY_H_

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp {

// How the target is estimated from a session.
enum class TrackingMode {
  kTight,    // the paper's tightly coupled EKF: every marker is a measurement
  kLoose,    // a loosely coupled EKF: a pose fitted from 3+ markers is the measurement
  kOtsOnly,  // no IMU: the pose fitted from 3+ markers, used as it arrives (latency not compensated)
};

// Parses "tight", "loose", "ots-only"; throws std::invalid_argument otherwise.
TrackingMode ParseTrackingMode(const std::string& name);
const char* TrackingModeName(TrackingMode mode);

struct NisSample {
  double t_s = 0.0;  // physical time of the fused frame
  double nis = 0.0;
  int dof = 0;
};

// The estimate at every IMU sample once the filter has started (kOtsOnly: the last received pose
// held at each IMU time). P_pose is the covariance of [dp; dtheta] of frame U (kOtsOnly: empty).
struct TrackingEstimate {
  TrackingMode mode = TrackingMode::kTight;
  std::vector<double> t_s;
  std::vector<Pose> W_T_O;
  std::vector<Eigen::Vector3d> W_v_U, U_b_a, U_b_w;
  std::vector<Matrix6d> P_pose;
  std::vector<NisSample> nis;
  OtsImuEkfCounters counters;
};

// Replays a session in time order (IMU by sample time, OTS frames by receive time) through the
// chosen estimator. Not real-time code: it allocates the whole trajectory.
TrackingEstimate ReplayTracking(const TrackingSession& session, TrackingMode mode);

// The same replay, its estimate handed over in pieces of at most `piece_rows` rows (> 0) as it is
// produced, so that a caller can write an hour at 500 Hz while the filter runs instead of holding
// it (0.9 GB with the covariances). Each piece holds the NIS of the frames fused during it and the
// counters so far; `take` may move the piece's contents away, the replay clears it after the call.
// Pieces without rows are not handed over. Returns the final counters. The concatenated pieces are
// the estimate of the overload above.
OtsImuEkfCounters ReplayTracking(const TrackingSession& session, TrackingMode mode,
                                 size_t piece_rows,
                                 const std::function<void(TrackingEstimate& piece)>& take);

}  // namespace mocomp

#endif  // MOCOMP_CORE_TRACKING_REPLAY_H_
