// Cost of the windowed smoother (issue 6 targets: one step of a 1 s window at 60 Hz < 20 ms,
// a 30 s batch < 2 s), on the default simulated tracking session (with its occlusion phases).
//
//   build/bench/smoother_bench
#include <algorithm>
#include <chrono>

#include <benchmark/benchmark.h>

#include "mocomp/calib/windowed_smoother.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::calib {
namespace {

const TrackingSession& DefaultSession() {
  static const TrackingSession session =
      sim::SimulateTrackingSession(sim::TrackingScenario::Default());
  return session;
}

// One frame of the 1 s fixed-lag smoother: the new state, the marginalisation of the state that
// leaves and the solve of the window (60 states, about 240 markers), after 5 s of warm-up.
void BM_SmootherWindowStep(benchmark::State& state) {
  const TrackingSession& s = DefaultSession();
  WindowedSmootherOptions o;
  o.window_s = 1.0;
  o.compute_covariance = state.range(0) != 0;
  WindowedSmoother smoother(s.filter, o);
  size_t i = 0, j = 0;
  auto next_frame = [&]() {
    while (i < s.imu.size() && s.imu[i].t_s <= s.ots[j].t_rx_s) smoother.AddImu(s.imu[i++]);
    smoother.AddFrame(s.ots[j++]);
  };
  while (s.ots[j].t_rx_s < 5.0) next_frame();
  double worst_s = 0.0;
  for (auto _ : state) {
    if (j >= s.ots.size()) {
      state.SkipWithError("session exhausted");
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    next_frame();
    worst_s = std::max(
        worst_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["worst_ms"] = 1e3 * worst_s;
  state.SetLabel(o.compute_covariance ? "with the leaving state's covariance" : "no covariance");
}
BENCHMARK(BM_SmootherWindowStep)->Arg(0)->Arg(1)->Iterations(1200)->Unit(benchmark::kMillisecond);

// `mocomp smooth --batch` on 30 s (1774 states): the EKF pass for the initial guess, the solve
// with the marker gate, and (arg 1) the covariances of all states.
void BM_SmootherBatch30s(benchmark::State& state) {
  const TrackingSession& s = DefaultSession();
  WindowedSmootherOptions o;
  o.compute_covariance = state.range(0) != 0;
  for (auto _ : state) {
    const SmootherResult r = SmoothSession(s, o);
    benchmark::DoNotOptimize(r.states.data());
  }
}
BENCHMARK(BM_SmootherBatch30s)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mocomp::calib

BENCHMARK_MAIN();
