// The real-time factor of the main job: one full default motion-compensation run (33 s
// simulated: 3 s at rest, 30 s of hand-held motion) in each mode, on one core; and one 3 kHz
// step of the compensator (predictive, with and without the adaptive velocity, and with the
// respiratory model).
//
//   build/bench/motion_compensation_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "mocomp/core/motion_compensation.h"
#include "mocomp/core/motion_predictor.h"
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

// Arg 0: the EKF's velocity, 1: the adaptive velocity, 2: and the respiratory model, which
// learns at each of the 60 Hz frames (one step in 50).
void BM_CompensatorStep(benchmark::State& state) {
  MotionCompensatorOptions o;
  o.adaptive_velocity = state.range(0) != 0;
  o.respiratory_prediction = state.range(0) == 2;
  MotionCompensator compensator(o);
  compensator.Reset(Pose::Identity());
  TargetEstimate target;
  target.initialised = true;
  target.W_v_O = Eigen::Vector3d(0.05, 0.0, 0.0);
  target.frame_period_s = 1.0 / 60.0;
  const Pose O_T_M_des = Pose::Identity();
  const double dt = 1.0 / 3000.0, latency_s = 0.03;
  double t = 0.0;
  for (auto _ : state) {
    t += dt;
    const double period_s = target.frame_period_s;
    const double frame_t = period_s * std::floor((t - latency_s) / period_s);
    target.W_T_O.translation() = Eigen::Vector3d(0.05 * std::sin(t), 0.0, 0.0);
    target.W_p_O_at_frame = Eigen::Vector3d(0.05 * std::sin(frame_t), 0.0, 0.0);
    target.frame_age_s = t - frame_t;
    benchmark::DoNotOptimize(compensator.Step(dt, target, O_T_M_des).translation().x());
  }
  state.SetLabel(o.respiratory_prediction ? "respiratory model"
                 : o.adaptive_velocity    ? "adaptive velocity"
                                          : "EKF velocity");
}
BENCHMARK(BM_CompensatorStep)->Arg(0)->Arg(1)->Arg(2);

// One sample of a 10 Hz respiratory trace into `mocomp predict`'s predictor, 100 ms ahead,
// after 200 s of samples (the analogues' library full: 1024 states of 36 steps searched).
void BM_MotionPredictorAdd(benchmark::State& state) {
  const char* names[] = {"rls", "analog", "rls-analog"};
  MotionPredictorOptions o;
  ParsePredictionMethod(names[state.range(0)], &o.method);
  MotionPredictor predictor(o);
  const auto at = [](double t) {
    return Eigen::Vector3d(5e-3 * std::sin(1.6 * t) + 1e-3 * std::sin(3.3 * t), 0.0,
                           2e-3 * std::cos(1.6 * t));
  };
  double t = 0.0;
  for (; t < 200.0; t += 0.1) predictor.Add(t, at(t));
  for (auto _ : state) {
    t += 0.1;
    predictor.Add(t, at(t));
    benchmark::DoNotOptimize(predictor.Predict().x());
  }
  state.SetLabel(names[state.range(0)]);
}
BENCHMARK(BM_MotionPredictorAdd)->Arg(0)->Arg(1)->Arg(2);

}  // namespace
}  // namespace mocomp

BENCHMARK_MAIN();
