#ifndef MOCOMP_CORE_TRACKING_ESTIMATE_H_
#define MOCOMP_CORE_TRACKING_ESTIMATE_H_

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_imu_ekf.h"

namespace mocomp {

// How the target is estimated from a session.
enum class TrackingMode {
  kTight,    // the paper's tightly coupled EKF: every marker is a measurement
  kLoose,    // a loosely coupled EKF: a pose fitted from 3+ markers is the measurement
  kOtsOnly,  // no IMU: the pose fitted from 3+ markers, used as it arrives (latency not
             // compensated)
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

// A source of an estimate in pieces: called once, it hands its estimate to `take` in pieces of
// at most `piece_rows` rows as it produces them and returns the final counters (ReplayInPieces in
// mocomp/offline/tracking_replay.h makes one of a session; io::WriteEstimateFiles writes one).
using EstimatePieceSource = std::function<OtsImuEkfCounters(
    size_t piece_rows, const std::function<void(TrackingEstimate& piece)>& take)>;

}  // namespace mocomp

#endif  // MOCOMP_CORE_TRACKING_ESTIMATE_H_
