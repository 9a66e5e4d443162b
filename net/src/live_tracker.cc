#include "mocomp/net/live_tracker.h"

#include "mocomp/core/check.h"

namespace mocomp::net {

const char* LiveStateName(LiveState state) {
  switch (state) {
    case LiveState::kNoEstimate:
      return "no estimate";
    case LiveState::kTracking:
      return "tracking";
    case LiveState::kBridging:
      return "bridging on the IMU";
    case LiveState::kLost:
      return "lost";
  }
  return "?";
}

bool LiveTrackerOptions::IsValid(std::string* why) const {
  if (!(bridging_after_s > 0.0 && lost_after_s > bridging_after_s)) {
    if (why) *why = "0 < bridging_after_s < lost_after_s expected";
    return false;
  }
  return true;
}

LiveTracker::LiveTracker(const OtsImuEkfOptions& filter, const LiveTrackerOptions& options)
    : ekf_(filter), options_(options) {
  ThrowUnlessValid(options_, "LiveTrackerOptions");
}

LiveReply LiveTracker::AddImu(const ImuSample& sample) {
  LiveReply reply;
  const bool accepted = ekf_.AddImu(sample);
  Update();
  if (accepted && ekf_.initialised()) {
    reply.has_pose = true;
    reply.t_s = ekf_.time_s();
    reply.W_T_O = ekf_.W_T_O();
  }
  return reply;
}

FrameResult LiveTracker::AddOtsFrame(const OtsFrame& frame) {
  const FrameResult r = ekf_.AddOtsFrame(frame);
  Update();
  return r;
}

void LiveTracker::Update() {
  LiveState next = LiveState::kNoEstimate;
  if (ekf_.initialised()) {
    // Since the newest fused frame arrived, as the motion compensator's supervisor counts it.
    const double since_s = ekf_.options().ots.CaptureTime(ekf_.time_s()) - ekf_.last_fused_time_s();
    next = since_s > options_.lost_after_s       ? LiveState::kLost
           : since_s > options_.bridging_after_s ? LiveState::kBridging
                                                 : LiveState::kTracking;
  }
  reacquired_ = ekf_.counters().reacquisitions > reacquisitions_;
  reacquisitions_ = ekf_.counters().reacquisitions;
  changed_ = next != state_ || reacquired_;
  state_ = next;
}

const char* LiveTracker::StatusText() const {
  return reacquired_ ? "reacquired" : LiveStateName(state_);
}

}  // namespace mocomp::net
