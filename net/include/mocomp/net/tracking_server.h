#ifndef MOCOMP_NET_TRACKING_SERVER_H_
#define MOCOMP_NET_TRACKING_SERVER_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "mocomp/core/motion_compensation.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/net/igtl_messages.h"
#include "mocomp/net/live_tracker.h"

namespace mocomp::net {

// `mocomp serve`: the live tracking service over OpenIGTLink (the protocol in
// igtl_messages.h). Inputs from any client are handled in the order they arrive; every IMU
// sample is answered, before the next input is read, with one TRANSFORM "Target" (W_T_O at the
// sample's time) or, before the filter has an estimate, a STRING "NoEstimate"; a STRING
// "Status" goes out when the tracking state changes and once per status period with the
// counters. Every client receives every output.
//
// Network input is untrusted: a message with a bad CRC, an unknown type or device, or a body
// that is not the type's layout is dropped and counted; a header that announces a body larger
// than max_body_bytes closes that connection only. A client that does not read loses the
// messages its queue has no room for (counted); it never delays the others.
// `mocomp serve --compensate`: the motion compensator on the same filter (core's
// ImuRateCompensator, one step per IMU sample). Besides Target, every IMU sample is answered with
// a TRANSFORM "Command" (the commanded W_T_M after the supervisor, translation in mm, the
// sample's time stamp) once the server knows where the robot is, a STRING "NoCommand" before; a
// STRING "Status" "supervisor: following" or "supervisor: holding (REASON)" goes out before the
// Command whenever that changes. Inputs besides the sensors: TRANSFORM "Robot" (the robot's
// marker pose W_T_M, mm) starts the compensator at rest there, if it has not started; STRING
// "Reset" (any text; also without --compensate) starts a new session: the filter and the
// compensator from scratch, as if the server had just started.
struct LiveCompensationOptions {
  bool enabled = false;
  MotionCompensatorOptions compensator;
  Pose O_T_M_des = Pose::Identity();  // the robot marker body's desired pose on the target
  // Centre the supervisor's workspace box on the robot's first pose (instead of the options').
  bool center_on_robot = true;
  bool IsValid(std::string* why) const;
};

struct TrackingServerOptions {
  std::string host = "127.0.0.1";  // loopback unless told otherwise
  int port = 18944;                // OpenIGTLink's; 0 takes a free port (port() tells which)
  uint64_t max_body_bytes = kMaxBodyBytes;
  size_t max_queued_bytes = size_t{1} << 20;  // per client
  int socket_send_buffer_bytes = 0;           // SO_SNDBUF of each client's socket; 0: the system's
  int max_clients = 32;
  double status_period_s = 1.0;
  LiveTrackerOptions tracker;
  LiveCompensationOptions compensation;
  bool IsValid(std::string* why) const;
};

struct TrackingServerCounters {
  int64_t connections = 0;
  int64_t connections_refused = 0;  // beyond max_clients
  int64_t connections_closed_oversize = 0;
  int64_t messages_in = 0;
  int64_t imu_samples = 0;
  int64_t frames = 0;
  int64_t dropped_bad_crc = 0;
  int64_t dropped_unknown_type = 0;
  int64_t dropped_unknown_device = 0;
  int64_t dropped_malformed = 0;
  int64_t robot_poses = 0;               // TRANSFORM Robot
  int64_t resets = 0;                    // STRING Reset
  int64_t commands = 0;                  // TRANSFORM Command sent
  int64_t messages_out = 0;              // queued to a client
  int64_t dropped_for_slow_clients = 0;  // not queued: that client's queue was full
};

// What Run() did: the counters, and the time from the arrival of an IMU message's last byte to
// its answer being handed to the sockets (microseconds; percentiles of all samples).
struct TrackingServerSummary {
  TrackingServerCounters counters;
  OtsImuEkfCounters filter;
  double latency_p50_us = 0.0, latency_p90_us = 0.0, latency_p99_us = 0.0, latency_max_us = 0.0;
  std::string ToString() const;
};

class TrackingServer {
 public:
  // Binds and listens; throws std::invalid_argument for invalid options and
  // std::runtime_error when the address cannot be bound.
  TrackingServer(const OtsImuEkfOptions& filter, const TrackingServerOptions& options);
  ~TrackingServer();
  TrackingServer(const TrackingServer&) = delete;
  TrackingServer& operator=(const TrackingServer&) = delete;

  int port() const;
  // Messages read so far; safe to call from another thread while Run() serves.
  int64_t messages_in() const;
  // Serves until `stop` becomes true (looked at every 50 ms at most), then closes every
  // connection. Call from one thread.
  void Run(const std::atomic<bool>& stop);
  TrackingServerSummary Summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocomp::net

#endif  // MOCOMP_NET_TRACKING_SERVER_H_
