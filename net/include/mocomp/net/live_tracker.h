#ifndef MOCOMP_NET_LIVE_TRACKER_H_
#define MOCOMP_NET_LIVE_TRACKER_H_

#include <string>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_imu_ekf.h"

namespace mocomp::net {

// What a client is told about the target, in the `Status` string.
enum class LiveState {
  kNoEstimate,  // the filter has not started (no frame with 3+ markers yet)
  kTracking,    // frames are being fused
  kBridging,    // no frame fused for a while: the pose comes from the IMU alone
  kLost,        // no frame fused for too long: the pose is not to be trusted
};

const char* LiveStateName(LiveState state);

struct LiveTrackerOptions {
  // Since the newest fused frame was received (s): bridging after this, lost after that.
  double bridging_after_s = 0.05;  // three frames at 60 Hz
  double lost_after_s = 0.5;
  bool IsValid(std::string* why) const;
};

// The one answer to an IMU sample: the latency-compensated W_T_O at the sample's time, once
// the filter has an estimate.
struct LiveReply {
  bool has_pose = false;
  double t_s = 0.0;
  Pose W_T_O = Pose::Identity();
};

// The live service's logic without its transport: the EKF of core (the same filter, fed in the
// same order, as `mocomp estimate`) and the state a client is told. Real-time code: no
// exceptions, no allocation per sample. A sample the filter rejects (NaN, time going back) is
// answered without a pose.
class LiveTracker {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit LiveTracker(const OtsImuEkfOptions& filter, const LiveTrackerOptions& options = {});

  LiveReply AddImu(const ImuSample& sample);
  FrameResult AddOtsFrame(const OtsFrame& frame);

  LiveState state() const { return state_; }
  // True when the last input changed the state, or when the filter started again from a frame
  // (reacquired); the text to send is StatusText().
  bool status_changed() const { return changed_; }
  // "tracking", "bridging on the IMU", "lost", "no estimate", or "reacquired" once after a
  // restart of the filter.
  const char* StatusText() const;
  const OtsImuEkf& filter() const { return ekf_; }

 private:
  void Update();

  OtsImuEkf ekf_;
  LiveTrackerOptions options_;
  LiveState state_ = LiveState::kNoEstimate;
  bool changed_ = false;
  bool reacquired_ = false;
  int64_t reacquisitions_ = 0;
};

}  // namespace mocomp::net

#endif  // MOCOMP_NET_LIVE_TRACKER_H_
