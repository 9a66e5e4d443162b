#include "live_commands.h"

#include <csignal>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mocomp/core/check.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/io/compensator_config.h"
#include "mocomp/io/session_io.h"
#include "mocomp/net/igtl_client.h"
#include "mocomp/net/igtl_messages.h"
#include "mocomp/net/tracking_server.h"

namespace mocomp::tools {
namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM: a signal handler can only reach this

extern "C" void StopOnSignal(int) { g_stop.store(true); }

// What `mocomp stream` counts of the server's answers.
struct StreamReplies {
  std::vector<double> t_s;
  std::vector<Pose> W_T_O;
  int64_t answers = 0;  // Target or NoEstimate: one per IMU sample sent
  int64_t no_estimate = 0;
  int64_t status = 0;
  std::string last_status;

  void Take(const net::DecodedMessage& m) {
    if (m.kind == net::MessageKind::kTransform && m.header.device == "Target") {
      ++answers;
      t_s.push_back(m.header.t_s);
      W_T_O.push_back(m.pose);
    } else if (m.kind == net::MessageKind::kString && m.header.device == "NoEstimate") {
      ++answers;
      ++no_estimate;
    } else if (m.kind == net::MessageKind::kString && m.header.device == "Status") {
      ++status;
      last_status = m.text;
    }
  }
};

}  // namespace

void AddServeCommand(CLI::App& app) {
  struct Args {
    std::string config, host = "127.0.0.1";
    int port = 18944;
    bool compensate = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "serve",
      "Live tracking over OpenIGTLink: the session config's EKF on SENSOR Imu and POINT "
      "Markers, answered with TRANSFORM Target");
  cmd->add_option("--config", a->config, "A session's config.yaml (filter, latency, markers...)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--host", a->host, "Address to listen on (loopback unless told otherwise)")
      ->capture_default_str();
  cmd->add_option("--port", a->port, "TCP port (0: any free one, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_flag("--compensate", a->compensate,
                "Also run the motion compensator (the config's compensator, supervisor and "
                "O_T_M_des): TRANSFORM Command per IMU sample once a TRANSFORM Robot came");
  cmd->callback([a]() {
    const OtsImuEkfOptions filter = io::ReadSessionConfig(a->config);
    net::TrackingServerOptions options;
    options.host = a->host;
    options.port = a->port;
    if (a->compensate) {
      const io::CompensatorConfig c = io::ReadCompensatorConfig(a->config);
      options.compensation.enabled = true;
      options.compensation.compensator = c.compensator;
      options.compensation.O_T_M_des = c.O_T_M_des;
      options.compensation.center_on_robot = !c.has_workspace_center;
    }
    net::TrackingServer server(filter, options);
    std::signal(SIGINT, StopOnSignal);
    std::signal(SIGTERM, StopOnSignal);
    const std::string what = a->compensate
                                 ? std::string("tracking and compensation, ") +
                                       CompensationModeName(options.compensation.compensator.mode)
                                 : "tracking";
    std::cout << "mocomp serve (" << what << "): listening on " << a->host << ":" << server.port()
              << std::endl;
    server.Run(g_stop);
    std::cout << "mocomp serve: stopped; " << server.Summary().ToString() << std::endl;
  });
}

void AddStreamCommand(CLI::App& app) {
  struct Args {
    std::string session, to, record;
    double speed = 1.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "stream", "Replay a session folder to a `mocomp serve` as OpenIGTLink messages");
  cmd->add_option("--session", a->session, "Session folder (config.yaml, imu.csv, ots.csv)")
      ->required();
  cmd->add_option("--to", a->to, "HOST:PORT of the server")->required();
  cmd->add_option("--speed", a->speed,
                  "1: real time, X: X times faster, 0: as fast as the server answers")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--record", a->record, "Write the Target poses received as TUM");
  cmd->callback([a]() {
    const TrackingSession session = io::ReadSession(a->session, /*read_truth=*/false);
    std::string host;
    int port = 0;
    net::ParseHostPort(a->to, &host, &port);
    net::IgtlClient client(host, port);
    StreamReplies replies;
    net::DecodedMessage m;
    const auto drain = [&](double timeout_s) {
      while (client.Receive(timeout_s, &m)) {
        replies.Take(m);
        timeout_s = 0.0;
      }
    };
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    const double t0 = session.imu.empty() ? 0.0 : session.imu.front().t_s;
    int64_t imu_sent = 0;
    size_t i = 0, j = 0;
    // In the order of the time stamps, an IMU sample before a frame of the same time: the order
    // in which `mocomp estimate` feeds the filter.
    while (i < session.imu.size() || j < session.ots.size()) {
      const bool imu = j >= session.ots.size() ||
                       (i < session.imu.size() && session.imu[i].t_s <= session.ots[j].t_rx_s);
      const double t = imu ? session.imu[i].t_s : session.ots[j].t_rx_s;
      if (a->speed > 0.0) {
        const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>((t - t0) / a->speed));
        while (Clock::now() < due) {
          drain(std::chrono::duration<double>(due - Clock::now()).count());
          MOCOMP_THROW_UNLESS(!client.closed(), "stream: the server closed the connection");
        }
      }
      client.Send(imu ? net::EncodeImu(session.imu[i++]) : net::EncodeMarkers(session.ots[j++]));
      if (!imu) continue;
      ++imu_sent;
      if (a->speed == 0.0) {
        // Lockstep: the answer to this sample before the next input.
        while (replies.answers < imu_sent && client.Receive(10.0, &m)) replies.Take(m);
        MOCOMP_THROW_UNLESS(replies.answers == imu_sent,
                            "stream: no answer to IMU sample " << imu_sent << " within 10 s");
      }
    }
    const Clock::time_point wait_until = Clock::now() + std::chrono::seconds(5);
    while (replies.answers < imu_sent && Clock::now() < wait_until && client.Receive(1.0, &m)) {
      replies.Take(m);
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    std::cout << "mocomp stream: sent " << imu_sent << " IMU samples and " << session.ots.size()
              << " frames in " << wall_s << " s; answers " << replies.answers << " (poses "
              << replies.t_s.size() << ", no estimate " << replies.no_estimate << "), status "
              << replies.status << (replies.last_status.empty() ? "" : " (last: ")
              << replies.last_status << (replies.last_status.empty() ? "" : ")") << "\n";
    if (!a->record.empty()) {
      const std::filesystem::path out(a->record);
      if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
      io::WriteTum(a->record, replies.t_s, replies.W_T_O);
      std::cout << "wrote " << a->record << "\n";
    }
    MOCOMP_THROW_UNLESS(replies.answers == imu_sent,
                        "stream: " << imu_sent - replies.answers << " IMU samples unanswered");
  });
}

}  // namespace mocomp::tools
