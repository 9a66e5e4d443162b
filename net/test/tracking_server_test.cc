#include "mocomp/net/tracking_server.h"

#include <sys/socket.h>

#include <atomic>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "mocomp/core/imu_rate_compensator.h"
#include "mocomp/core/se3.h"
#include "mocomp/net/igtl_client.h"
#include "mocomp/offline/tracking_replay.h"
#include "mocomp_testing.h"

namespace mocomp::net {
namespace {

// A server on a free loopback port, run on a thread for the test's lifetime.
class ServerOnAThread {
 public:
  explicit ServerOnAThread(const OtsImuEkfOptions& filter, TrackingServerOptions o = {}) {
    o.port = 0;
    server_ = std::make_unique<TrackingServer>(filter, o);
    thread_ = std::thread([this] { server_->Run(stop_); });
  }
  ~ServerOnAThread() { Stop(); }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return server_->port(); }
  // Waits (at most 5 s) until the server has read n messages.
  void WaitFor(int64_t n) {
    for (int k = 0; k < 500 && server_->messages_in() < n; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  TrackingServerSummary Summary() {
    Stop();
    return server_->Summary();
  }

 private:
  std::unique_ptr<TrackingServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Sends the session in `mocomp estimate`'s order (the first imu_count IMU samples, and with all
// of them the frames after the last one too) and collects every answer to an IMU sample.
struct Answers {
  std::vector<double> t_s;
  std::vector<Pose> W_T_O;
  int no_estimate = 0;
};

Answers Stream(IgtlClient* c, const TrackingSession& s, size_t imu_count) {
  Answers a;
  size_t i = 0, j = 0;
  const bool all = imu_count == s.imu.size();
  while (i < imu_count || (all && j < s.ots.size())) {
    const bool imu = j >= s.ots.size() || (i < imu_count && s.imu[i].t_s <= s.ots[j].t_rx_s);
    if (!imu) {
      c->Send(EncodeMarkers(s.ots[j++]));
      continue;
    }
    c->Send(EncodeImu(s.imu[i++]));
    DecodedMessage m;
    // Status strings may come too; the answer is the one Target or NoEstimate.
    while (c->Receive(5.0, &m)) {
      if (m.kind == MessageKind::kTransform) {
        a.t_s.push_back(m.header.t_s);
        a.W_T_O.push_back(m.pose);
        break;
      }
      if (m.kind == MessageKind::kString && m.header.device == "NoEstimate") {
        ++a.no_estimate;
        break;
      }
    }
  }
  return a;
}

TEST(TrackingServer, ServedPosesEqualTheOfflineFilter) {
  const TrackingSession session = testing::AnalyticSession(2.0, 0.8, 1.2);
  ServerOnAThread server(session.filter);
  IgtlClient client("127.0.0.1", server.port());
  const Answers served = Stream(&client, session, session.imu.size());
  const TrackingEstimate offline = ReplayTracking(session, TrackingMode::kTight);
  // Every sample answered: NoEstimate until the first frame, then one pose each.
  ASSERT_EQ(served.t_s.size(), offline.t_s.size());
  EXPECT_EQ(served.no_estimate + served.t_s.size(), session.imu.size());
  double worst_m = 0.0;
  for (size_t k = 0; k < served.t_s.size(); ++k) {
    EXPECT_NEAR(served.t_s[k], offline.t_s[k], 1e-9);
    worst_m = std::max(worst_m, Distance(served.W_T_O[k], offline.W_T_O[k]).translation_m);
  }
  // The same filter: only float32 millimetres in POINT and TRANSFORM differ (< 0.005 mm).
  EXPECT_LT(worst_m, 5e-6);
  server.WaitFor(static_cast<int64_t>(session.imu.size() + session.ots.size()));
  const TrackingServerSummary sum = server.Summary();
  EXPECT_EQ(sum.counters.imu_samples, static_cast<int64_t>(session.imu.size()));
  EXPECT_EQ(sum.filter.frames_fused, offline.counters.frames_fused);
}

TEST(TrackingServer, BadMessagesCostThemselvesAndAnOversizeBodyItsConnection) {
  const TrackingSession session = testing::AnalyticSession(0.5);
  ServerOnAThread server(session.filter);
  {
    IgtlClient a("127.0.0.1", server.port());
    std::vector<uint8_t> bad = EncodeImu(session.imu[0]);
    bad.back() ^= 0x40;
    a.Send(bad);                                                            // bad CRC
    a.Send(EncodeRaw("IMAGE", "Camera", 0.0, {1, 2, 3, 4}));                // unknown type
    a.Send(EncodeRaw("SENSOR", "Gyro", 0.0, std::vector<uint8_t>(58, 0)));  // unknown device
    const Answers ok = Stream(&a, session, 10);  // the connection still serves
    EXPECT_EQ(ok.no_estimate + ok.t_s.size(), 10u);
    // A header that announces 2 GiB: that connection is closed, nothing else happens.
    std::vector<uint8_t> huge = EncodeRaw("SENSOR", "Imu", 0.0, {});
    huge[42] = 0x80;  // body size, the high byte of its lower half
    a.Send(huge);
    DecodedMessage m;
    while (a.Receive(2.0, &m)) {
    }
    EXPECT_TRUE(a.closed());
  }
  IgtlClient b("127.0.0.1", server.port());  // a new client is served
  b.Send(EncodeImu(session.imu[20]));
  DecodedMessage m;
  bool answered = false;
  while (!answered && b.Receive(5.0, &m)) {
    answered = m.kind == MessageKind::kTransform || m.header.device == "NoEstimate";
  }
  EXPECT_TRUE(answered);
  const TrackingServerCounters c = server.Summary().counters;
  EXPECT_EQ(c.dropped_bad_crc, 1);
  EXPECT_EQ(c.dropped_unknown_type, 1);
  EXPECT_EQ(c.dropped_unknown_device, 1);
  EXPECT_EQ(c.connections_closed_oversize, 1);
  EXPECT_EQ(c.connections, 2);
}

TEST(TrackingServer, EveryClientGetsTheAnswersAndASlowOneDelaysNobody) {
  const TrackingSession session = testing::AnalyticSession(6.0);
  TrackingServerOptions o;
  // Small buffers on both sides, so that the slow client's share fills within the session.
  o.max_queued_bytes = 65536;  // 600 answers of slack for the listener
  o.socket_send_buffer_bytes = 4096;
  ServerOnAThread server(session.filter, o);
  IgtlClient sender("127.0.0.1", server.port());
  IgtlClient listener("127.0.0.1", server.port());
  IgtlClient slow("127.0.0.1", server.port(), /*receive_buffer_bytes=*/4096);  // never reads
  std::this_thread::sleep_for(std::chrono::milliseconds(100));                 // all three accepted
  size_t heard = 0;
  std::thread listen([&] {
    DecodedMessage m;
    while (listener.Receive(1.0, &m)) {
      if (m.kind == MessageKind::kTransform) ++heard;
    }
  });
  const Answers a = Stream(&sender, session, session.imu.size());
  listen.join();
  EXPECT_EQ(a.no_estimate + a.t_s.size(), session.imu.size());
  EXPECT_EQ(heard, a.t_s.size());
  const TrackingServerCounters c = server.Summary().counters;
  EXPECT_GT(c.dropped_for_slow_clients, 0);
}

// What a client's message becomes at the server: decoded from its bytes (float32 millimetres).
DecodedMessage AsReceived(const std::vector<uint8_t>& bytes) {
  return DecodeMessage(ParseHeader(bytes.data()), bytes.data() + kHeaderBytes,
                       bytes.size() - kHeaderBytes);
}

TEST(TrackingServer, CompensatesOnceTheRobotPoseCameAndAResetStartsOver) {
  const TrackingSession session = testing::AnalyticSession(1.5);
  TrackingServerOptions o;
  o.compensation.enabled = true;
  o.compensation.O_T_M_des = MakePose(Eigen::Vector3d(0.0, 0.0, 0.15));
  ServerOnAThread server(session.filter, o);
  IgtlClient client("127.0.0.1", server.port());
  // The server's loop, replayed here on what it receives.
  OtsImuEkf ekf(session.filter);
  std::optional<ImuRateCompensator> here;
  const Pose W_T_M0 = MakePose(Eigen::Vector3d(0.02, -0.01, 0.16));
  const size_t robot_after = 5;
  size_t j = 0, commands = 0, no_command = 0;
  int following = 0;
  double worst_m = 0.0;
  for (size_t i = 0; i < session.imu.size(); ++i) {
    while (j < session.ots.size() && session.ots[j].t_rx_s < session.imu[i].t_s) {
      const std::vector<uint8_t> frame = EncodeMarkers(session.ots[j++]);
      client.Send(frame);
      ekf.AddOtsFrame(AsReceived(frame).frame);
    }
    if (i == robot_after) {
      const std::vector<uint8_t> robot = EncodeTransform("Robot", session.imu[i].t_s, W_T_M0);
      client.Send(robot);
      const DecodedMessage received = AsReceived(robot);
      MotionCompensatorOptions c = o.compensation.compensator;
      c.supervisor.W_workspace_center = received.pose.translation();
      here.emplace(c);
      here->Reset(received.header.t_s, received.pose);
    }
    const std::vector<uint8_t> imu = EncodeImu(session.imu[i]);
    client.Send(imu);
    const DecodedMessage in = AsReceived(imu);
    ekf.AddImu(in.imu);
    DecodedMessage m;
    for (;;) {  // Target or NoEstimate, Status, then Command or NoCommand
      ASSERT_TRUE(client.Receive(5.0, &m)) << "no answer to IMU sample " << i;
      if (m.kind == MessageKind::kString && m.text == "supervisor: following") ++following;
      if (m.header.device == "NoCommand") {
        ++no_command;
        break;
      }
      if (m.header.device == "Command") {
        ++commands;
        ASSERT_TRUE(here.has_value());
        EXPECT_EQ(m.header.t_s, in.imu.t_s);
        const Pose& expected = here->Step(in.imu.t_s, ekf, o.compensation.O_T_M_des);
        worst_m = std::max(worst_m, Distance(m.pose, expected).translation_m);
        break;
      }
    }
  }
  EXPECT_EQ(no_command, robot_after);
  EXPECT_EQ(commands, session.imu.size() - robot_after);
  EXPECT_EQ(following, 1);  // told once, when the supervisor started to follow
  // The same code on the same inputs: only the command's float32 millimetres differ.
  EXPECT_LT(worst_m, 1e-6);

  // A new session: the filter and the compensator start from scratch (the time goes back).
  client.Send(EncodeString("Reset", 0.0, ""));
  client.Send(EncodeImu(session.imu[0]));
  std::vector<std::string> devices;
  DecodedMessage m;
  while (devices.size() < 2 && client.Receive(5.0, &m)) {
    if (m.header.device != "Status") devices.push_back(m.header.device);
  }
  EXPECT_EQ(devices, (std::vector<std::string>{"NoEstimate", "NoCommand"}));
  const TrackingServerCounters c = server.Summary().counters;
  EXPECT_EQ(c.robot_poses, 1);
  EXPECT_EQ(c.resets, 1);
  EXPECT_EQ(c.commands, static_cast<int64_t>(commands));
  EXPECT_EQ(c.dropped_unknown_device, 0);
}

TEST(TrackingServer, WithoutCompensateARobotPoseIsAnUnknownDevice) {
  const TrackingSession session = testing::AnalyticSession(0.3);
  ServerOnAThread server(session.filter);
  IgtlClient client("127.0.0.1", server.port());
  client.Send(EncodeTransform("Robot", 0.0, Pose::Identity()));
  client.Send(EncodeString("Hello", 0.0, "?"));
  const Answers a = Stream(&client, session, 10);
  EXPECT_EQ(a.no_estimate + a.t_s.size(), 10u);
  const TrackingServerCounters c = server.Summary().counters;
  EXPECT_EQ(c.dropped_unknown_device, 2);
  EXPECT_EQ(c.robot_poses, 0);
  EXPECT_EQ(c.commands, 0);
}

}  // namespace
}  // namespace mocomp::net
