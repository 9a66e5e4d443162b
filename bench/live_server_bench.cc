// The live server (issue 18 targets: round trip from sending an IMU SENSOR to receiving its
// TRANSFORM on loopback, median < 0.5 ms and 99th percentile < 2 ms; the same to its Command with
// --compensate) and its own work per message, without the sockets.
//
//   build/bench/live_server_bench
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "mocomp/net/igtl_client.h"
#include "mocomp/net/igtl_messages.h"
#include "mocomp/net/live_tracker.h"
#include "mocomp/net/tracking_server.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::net {
namespace {

const TrackingSession& Session() {
  static const TrackingSession s = [] {
    sim::TrackingScenario sc = sim::TrackingScenario::Default();
    sc.duration_s = 20.0;
    return sim::SimulateTrackingSession(sc);
  }();
  return s;
}

// The session's messages in `mocomp estimate`'s order; true for an IMU sample.
std::vector<std::pair<bool, std::vector<uint8_t>>> Messages() {
  const TrackingSession& s = Session();
  std::vector<std::pair<bool, std::vector<uint8_t>>> out;
  size_t i = 0, j = 0;
  while (i < s.imu.size() || j < s.ots.size()) {
    const bool imu = j >= s.ots.size() || (i < s.imu.size() && s.imu[i].t_s <= s.ots[j].t_rx_s);
    out.emplace_back(imu, imu ? EncodeImu(s.imu[i++]) : EncodeMarkers(s.ots[j++]));
  }
  return out;
}

// Send an IMU sample, wait for its answer: wall time per round trip, with the median and the
// 99th percentile over the run as counters (us). Argument 1: `serve --compensate`, the answer
// waited for is the Command (after the Target).
void BM_RoundTripImuToTransform(benchmark::State& state) {
  const std::vector<std::pair<bool, std::vector<uint8_t>>> messages = Messages();
  const bool compensate = state.range(0) == 1;
  TrackingServerOptions o;
  o.port = 0;
  o.compensation.enabled = compensate;
  o.compensation.O_T_M_des = Pose(Eigen::Translation3d(0.0, 0.0, 0.15));
  TrackingServer server(Session().filter, o);
  std::atomic<bool> stop{false};
  std::thread serving([&] { server.Run(stop); });
  std::vector<double> us;
  {
    IgtlClient client("127.0.0.1", server.port());
    size_t k = 0;
    DecodedMessage m;
    const auto start = [&] {  // a new session: the robot where the tool points at the start
      client.Send(EncodeString("Reset", 0.0, ""));
      const Pose W_T_M = Session().truth_W_T_O.front().T * o.compensation.O_T_M_des;
      if (compensate) client.Send(EncodeTransform("Robot", 0.0, W_T_M));
    };
    start();
    for (auto _ : state) {
      if (k == messages.size()) {  // a new lap
        k = 0;
        start();
      }
      while (!messages[k].first) client.Send(messages[k++].second);
      const auto t0 = std::chrono::steady_clock::now();
      client.Send(messages[k++].second);
      while (client.Receive(5.0, &m) &&
             !(compensate ? m.header.device == "Command"
                          : m.kind == MessageKind::kTransform || m.header.device == "NoEstimate")) {
      }
      us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  stop = true;
  serving.join();
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[static_cast<size_t>(0.99 * static_cast<double>(us.size() - 1))];
}
BENCHMARK(BM_RoundTripImuToTransform)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(8000)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// The server's own work per message of a session (IMU samples and frames): decode, the
// filter's step, encode the answer.
void BM_ServerWorkPerMessage(benchmark::State& state) {
  const std::vector<std::pair<bool, std::vector<uint8_t>>> messages = Messages();
  LiveTracker tracker(Session().filter);
  size_t k = 0;
  for (auto _ : state) {
    if (k == messages.size()) {
      state.PauseTiming();
      tracker = LiveTracker(Session().filter);
      k = 0;
      state.ResumeTiming();
    }
    const std::vector<uint8_t>& bytes = messages[k].second;
    const bool imu = messages[k++].first;
    const DecodedMessage m = DecodeMessage(ParseHeader(bytes.data()), bytes.data() + kHeaderBytes,
                                           bytes.size() - kHeaderBytes);
    if (imu) {
      const LiveReply r = tracker.AddImu(m.imu);
      benchmark::DoNotOptimize(r.has_pose ? EncodeTransform("Target", m.header.t_s, r.W_T_O)
                                          : EncodeString("NoEstimate", m.header.t_s, "no"));
    } else {
      tracker.AddOtsFrame(m.frame);
    }
  }
}
BENCHMARK(BM_ServerWorkPerMessage)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mocomp::net

BENCHMARK_MAIN();
