// The real-time factor of the main job: one full default motion-compensation run (33 s
// simulated: 3 s at rest, 30 s of hand-held motion) in each mode, on one core.
//
//   build/bench/motion_compensation_bench
#include <benchmark/benchmark.h>

#include "mocomp/sim/motion_compensation_experiment.h"

namespace mocomp {
namespace {

void BM_DefaultMotionCompensationRun(benchmark::State& state) {
  const sim::MotionCompensationOptions o;
  const auto mode = static_cast<CompensationMode>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::RunMotionCompensation(o, mode).summary.tool_error_mm.rms);
  }
  const double simulated_s = o.scenario.settle_s + o.scenario.duration_s;
  state.counters["real_time_factor"] = benchmark::Counter(
      simulated_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(CompensationModeName(mode));
}
BENCHMARK(BM_DefaultMotionCompensationRun)
    ->Arg(static_cast<int>(CompensationMode::kPaper))
    ->Arg(static_cast<int>(CompensationMode::kPredictive))
    ->Unit(benchmark::kSecond)
    ->Iterations(2);

}  // namespace
}  // namespace mocomp

BENCHMARK_MAIN();
