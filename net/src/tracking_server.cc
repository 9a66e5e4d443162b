#include "mocomp/net/tracking_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mocomp/core/check.h"
#include "mocomp/core/imu_rate_compensator.h"

namespace mocomp::net {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kReadChunk = 64 * 1024;
constexpr int kLatencyBins = 100000;  // 1 us each; beyond: the maximum only

struct Client {
  int fd = -1;
  std::vector<uint8_t> in;
  size_t in_start = 0;  // bytes of `in` already handled
  std::deque<std::vector<uint8_t>> out;
  size_t out_offset = 0;  // of out.front()
  size_t out_bytes = 0;
  bool close = false;
};

void SetNonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

// A percentile of a 1 us histogram (and the overflow past it, as the maximum).
double Percentile(const std::vector<int64_t>& bins, int64_t total, double max_us, double p) {
  if (total == 0) return 0.0;
  const auto rank = static_cast<int64_t>(p * static_cast<double>(total - 1));
  int64_t seen = 0;
  for (int b = 0; b < kLatencyBins; ++b) {
    seen += bins[b];
    if (seen > rank) return b + 0.5;
  }
  return max_us;
}

}  // namespace

bool TrackingServerOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (port < 0 || port > 65535) return fail("port must be in [0, 65535]");
  if (max_body_bytes < 1024 || max_body_bytes > (uint64_t{1} << 30)) {
    return fail("max_body_bytes must be in [1 KiB, 1 GiB]");
  }
  if (max_queued_bytes < 4096) return fail("max_queued_bytes must be at least 4 KiB");
  if (max_clients < 1) return fail("max_clients must be positive");
  if (socket_send_buffer_bytes < 0) return fail("socket_send_buffer_bytes must be >= 0");
  if (!(status_period_s > 0.0)) return fail("status_period_s must be positive");
  return tracker.IsValid(why) && compensation.IsValid(why);
}

bool LiveCompensationOptions::IsValid(std::string* why) const {
  if (!enabled) return true;
  if (!O_T_M_des.matrix().allFinite()) {
    if (why) *why = "compensation: O_T_M_des must be finite";
    return false;
  }
  return compensator.IsValid(why);
}

std::string TrackingServerSummary::ToString() const {
  const TrackingServerCounters& c = counters;
  std::ostringstream os;
  os << "messages in " << c.messages_in << " (IMU " << c.imu_samples << ", frames " << c.frames
     << "), out " << c.messages_out << "; dropped: bad CRC " << c.dropped_bad_crc
     << ", unknown type " << c.dropped_unknown_type << ", unknown device "
     << c.dropped_unknown_device << ", malformed " << c.dropped_malformed << ", for slow clients "
     << c.dropped_for_slow_clients << "; connections " << c.connections
     << " (closed for an oversize body " << c.connections_closed_oversize << ", refused "
     << c.connections_refused << "); robot poses " << c.robot_poses << ", commands " << c.commands
     << ", resets " << c.resets << "; filter: frames fused " << filter.frames_fused
     << ", markers gated " << filter.markers_gated << "; answer latency us: median "
     << latency_p50_us << ", p90 " << latency_p90_us << ", p99 " << latency_p99_us << ", max "
     << latency_max_us;
  return os.str();
}

struct TrackingServer::Impl {
  Impl(const OtsImuEkfOptions& filter_options, const TrackingServerOptions& o)
      : options(o),
        filter(filter_options),
        tracker(std::in_place, filter_options, o.tracker),
        latency_bins(kLatencyBins, 0) {}

  TrackingServerOptions options;
  OtsImuEkfOptions filter;
  std::optional<LiveTracker> tracker;             // re-made by a Reset
  std::optional<ImuRateCompensator> compensator;  // made at the first Robot pose
  std::optional<HoldReason> supervisor_reason;    // as last told; none: not yet
  int listen_fd = -1;
  int port = 0;
  std::vector<Client> clients;
  TrackingServerCounters counters;
  std::vector<int64_t> latency_bins;
  int64_t latency_count = 0;
  double latency_max_us = 0.0;
  double last_t_s = 0.0;                // of the newest input, for the status messages' time stamps
  std::atomic<int64_t> messages_in{0};  // counters.messages_in, for other threads

  void Listen() {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
    addrinfo* found = nullptr;
    const std::string service = std::to_string(options.port);
    const int rc = getaddrinfo(options.host.c_str(), service.c_str(), &hints, &found);
    if (rc != 0) {
      throw std::runtime_error("serve: " + options.host + ": " + gai_strerror(rc));
    }
    std::string why = "no address";
    for (addrinfo* a = found; a != nullptr && listen_fd < 0; a = a->ai_next) {
      const int fd = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
      if (fd < 0) continue;
      const int one = 1;
      setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
      if (bind(fd, a->ai_addr, a->ai_addrlen) == 0 && listen(fd, 16) == 0) {
        listen_fd = fd;
      } else {
        why = std::strerror(errno);
        close(fd);
      }
    }
    freeaddrinfo(found);
    if (listen_fd < 0) {
      throw std::runtime_error("serve: cannot listen on " + options.host + ":" + service + ": " +
                               why);
    }
    SetNonBlocking(listen_fd);
    sockaddr_storage addr{};
    socklen_t len = sizeof(addr);
    getsockname(listen_fd, reinterpret_cast<sockaddr*>(&addr), &len);
    port = ntohs(addr.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port
                                            : reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
  }

  void Accept() {
    for (;;) {
      const int fd = accept(listen_fd, nullptr, nullptr);
      if (fd < 0) return;  // EAGAIN: none waiting (or an error the next poll will show)
      if (static_cast<int>(clients.size()) >= options.max_clients) {
        ++counters.connections_refused;
        close(fd);
        continue;
      }
      SetNonBlocking(fd);
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
      if (options.socket_send_buffer_bytes > 0) {
        setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &options.socket_send_buffer_bytes,
                   sizeof(options.socket_send_buffer_bytes));
      }
      Client c;
      c.fd = fd;
      clients.push_back(std::move(c));
      ++counters.connections;
    }
  }

  void Broadcast(const std::vector<uint8_t>& message) {
    for (Client& c : clients) {
      if (c.close) continue;
      if (c.out_bytes + message.size() > options.max_queued_bytes) {
        ++counters.dropped_for_slow_clients;
        continue;
      }
      c.out.push_back(message);
      c.out_bytes += message.size();
      ++counters.messages_out;
    }
  }

  void Flush(Client& c) {
    while (!c.out.empty() && !c.close) {
      const std::vector<uint8_t>& m = c.out.front();
      const ssize_t n = send(c.fd, m.data() + c.out_offset, m.size() - c.out_offset, MSG_NOSIGNAL);
      if (n < 0) {
        if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) c.close = true;
        return;
      }
      c.out_offset += static_cast<size_t>(n);
      if (c.out_offset == m.size()) {
        c.out_bytes -= m.size();
        c.out.pop_front();
        c.out_offset = 0;
      }
    }
  }

  void FlushAll() {
    for (Client& c : clients) Flush(c);
  }

  void SendStatusIfChanged() {
    if (tracker->status_changed()) {
      Broadcast(EncodeString("Status", last_t_s, tracker->StatusText()));
    }
  }

  // The compensator's answer to the IMU sample of time t_s that the filter has just taken.
  void Compensate(double t_s) {
    if (!compensator) {
      Broadcast(EncodeString("NoCommand", t_s, "no robot pose yet"));
      return;
    }
    const Pose& W_T_M = compensator->Step(t_s, tracker->filter(), options.compensation.O_T_M_des);
    const SafetySupervisor& sup = compensator->compensator().supervisor();
    if (!supervisor_reason || *supervisor_reason != sup.reason()) {
      supervisor_reason = sup.reason();
      Broadcast(EncodeString(
          "Status", t_s,
          sup.holding() ? std::string("supervisor: holding (") + HoldReasonName(sup.reason()) + ")"
                        : std::string("supervisor: following")));
    }
    Broadcast(EncodeTransform("Command", t_s, W_T_M));
    ++counters.commands;
  }

  void StartCompensator(double t_s, const Pose& W_T_M) {
    ++counters.robot_poses;
    if (compensator) return;
    MotionCompensatorOptions c = options.compensation.compensator;
    if (options.compensation.center_on_robot) {
      c.supervisor.W_workspace_center = W_T_M.translation();
    }
    compensator.emplace(c);
    compensator->Reset(t_s, W_T_M);
    supervisor_reason.reset();
  }

  void Reset() {
    ++counters.resets;
    tracker.emplace(filter, options.tracker);
    compensator.reset();
    supervisor_reason.reset();
  }

  void Handle(const DecodedMessage& m, Clock::time_point arrived) {
    ++counters.messages_in;
    messages_in.store(counters.messages_in);
    switch (m.kind) {
      case MessageKind::kImu: {
        ++counters.imu_samples;
        last_t_s = m.imu.t_s;
        const LiveReply r = tracker->AddImu(m.imu);
        // The answer carries the sample's own time stamp (the filter's time is the sample's).
        Broadcast(r.has_pose ? EncodeTransform("Target", m.header.t_s, r.W_T_O)
                             : EncodeString("NoEstimate", m.header.t_s, "no estimate yet"));
        SendStatusIfChanged();
        if (options.compensation.enabled) Compensate(m.imu.t_s);
        FlushAll();
        RecordLatency(arrived);
        return;
      }
      case MessageKind::kMarkers:
        ++counters.frames;
        last_t_s = m.frame.t_rx_s;
        tracker->AddOtsFrame(m.frame);
        SendStatusIfChanged();
        return;
      case MessageKind::kBadCrc:
        ++counters.dropped_bad_crc;
        return;
      case MessageKind::kUnknownType:
        ++counters.dropped_unknown_type;
        return;
      case MessageKind::kUnknownDevice:
        ++counters.dropped_unknown_device;
        return;
      case MessageKind::kTransform:
        if (m.header.device == "Robot" && options.compensation.enabled) {
          StartCompensator(m.header.t_s, m.pose);
        } else {
          ++counters.dropped_unknown_device;
        }
        return;
      case MessageKind::kString:
        if (m.header.device == "Reset") {
          Reset();
        } else {
          ++counters.dropped_unknown_device;
        }
        return;
      case MessageKind::kMalformed:
        ++counters.dropped_malformed;
        return;
    }
  }

  void RecordLatency(Clock::time_point arrived) {
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - arrived).count();
    ++latency_count;
    latency_max_us = std::max(latency_max_us, us);
    if (us < kLatencyBins) ++latency_bins[static_cast<int>(us)];
  }

  // Reads what the client sent and handles every complete message in it.
  void Read(Client& c) {
    uint8_t chunk[kReadChunk];
    const ssize_t n = recv(c.fd, chunk, sizeof(chunk), 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      c.close = true;
      return;
    }
    if (n < 0) return;
    const Clock::time_point arrived = Clock::now();
    c.in.insert(c.in.end(), chunk, chunk + n);
    while (!c.close && c.in.size() - c.in_start >= kHeaderBytes) {
      const MessageHeader h = ParseHeader(c.in.data() + c.in_start);
      if (h.body_bytes > options.max_body_bytes) {
        // The stream cannot be resynchronised without reading the body: this connection only.
        ++counters.connections_closed_oversize;
        c.close = true;
        return;
      }
      const size_t whole = kHeaderBytes + static_cast<size_t>(h.body_bytes);
      if (c.in.size() - c.in_start < whole) break;
      Handle(DecodeMessage(h, c.in.data() + c.in_start + kHeaderBytes,
                           static_cast<size_t>(h.body_bytes)),
             arrived);
      c.in_start += whole;
    }
    if (c.in_start > 0 && (c.in_start == c.in.size() || c.in_start > kReadChunk)) {
      c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(c.in_start));
      c.in_start = 0;
    }
  }

  std::string CountersText() const {
    const TrackingServerCounters& k = counters;
    const OtsImuEkfCounters& f = tracker->filter().counters();
    std::ostringstream os;
    os << "counters: in " << k.messages_in << " out " << k.messages_out << " imu " << k.imu_samples
       << " frames " << k.frames << " fused " << f.frames_fused << " gated " << f.markers_gated
       << " dropped crc " << k.dropped_bad_crc << " type " << k.dropped_unknown_type << " device "
       << k.dropped_unknown_device << " malformed " << k.dropped_malformed << " slow "
       << k.dropped_for_slow_clients << " state " << LiveStateName(tracker->state());
    return os.str();
  }
};

TrackingServer::TrackingServer(const OtsImuEkfOptions& filter,
                               const TrackingServerOptions& options) {
  ThrowUnlessValid(options, "TrackingServerOptions");
  impl_ = std::make_unique<Impl>(filter, options);
  impl_->Listen();
}

TrackingServer::~TrackingServer() {
  for (Client& c : impl_->clients) close(c.fd);
  if (impl_->listen_fd >= 0) close(impl_->listen_fd);
}

int TrackingServer::port() const { return impl_->port; }

int64_t TrackingServer::messages_in() const { return impl_->messages_in.load(); }

void TrackingServer::Run(const std::atomic<bool>& stop) {
  Impl& s = *impl_;
  Clock::time_point next_status = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(s.options.status_period_s));
  std::vector<pollfd> fds;
  while (!stop.load()) {
    fds.assign(1, pollfd{s.listen_fd, POLLIN, 0});
    for (const Client& c : s.clients) {
      fds.push_back({c.fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
    }
    if (poll(fds.data(), fds.size(), 50) < 0 && errno != EINTR) break;
    if (fds[0].revents & POLLIN) s.Accept();
    // Clients in the order of the poll set (those accepted just now come in the next round).
    const size_t polled = fds.size() - 1;
    for (size_t k = 0; k < polled && k < s.clients.size(); ++k) {
      Client& c = s.clients[k];
      const short ev = fds[k + 1].revents;
      if (ev & (POLLERR | POLLNVAL)) c.close = true;
      if (!c.close && (ev & (POLLIN | POLLHUP))) s.Read(c);
      if (!c.close && (ev & POLLOUT)) s.Flush(c);
    }
    if (Clock::now() >= next_status && !s.clients.empty()) {
      s.Broadcast(EncodeString("Status", s.last_t_s, s.CountersText()));
      s.FlushAll();
      next_status = Clock::now() + period;
    }
    for (Client& c : s.clients) {
      if (c.close) close(c.fd);
    }
    s.clients.erase(
        std::remove_if(s.clients.begin(), s.clients.end(), [](const Client& c) { return c.close; }),
        s.clients.end());
  }
  for (Client& c : s.clients) {
    s.Flush(c);
    close(c.fd);
  }
  s.clients.clear();
}

TrackingServerSummary TrackingServer::Summary() const {
  const Impl& s = *impl_;
  TrackingServerSummary out;
  out.counters = s.counters;
  out.filter = s.tracker->filter().counters();
  out.latency_p50_us = Percentile(s.latency_bins, s.latency_count, s.latency_max_us, 0.50);
  out.latency_p90_us = Percentile(s.latency_bins, s.latency_count, s.latency_max_us, 0.90);
  out.latency_p99_us = Percentile(s.latency_bins, s.latency_count, s.latency_max_us, 0.99);
  out.latency_max_us = s.latency_max_us;
  return out;
}

}  // namespace mocomp::net
