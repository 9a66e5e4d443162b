// Robot-world/hand-eye calibration of 100 samples (issue 4 target: under 100 ms), including the
// OpenCV start, the Ceres solve and the covariance.
//
//   build/bench/calibration_bench
#include <benchmark/benchmark.h>

#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/sim/calibration_experiment.h"

namespace mocomp {
namespace {

void BM_RobotWorldHandEye100Samples(benchmark::State& state) {
  sim::CalibrationScenario sc;
  sc.num_samples = static_cast<int>(state.range(0));
  const sim::CalibrationData d = sim::SimulateCalibration(sc);
  for (auto _ : state) {
    benchmark::DoNotOptimize(calib::SolveRobotWorldHandEye(d.session).rms_residual_m);
  }
}
BENCHMARK(BM_RobotWorldHandEye100Samples)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond);

// The same with the distributed error model (28 DH and joint-offset corrections, their priors,
// the null-space analysis and the covariance), on an arm with DH errors.
void BM_RobotWorldHandEyeWithKinematics(benchmark::State& state) {
  sim::CalibrationScenario sc;
  sc.num_samples = static_cast<int>(state.range(0));
  sc.kinematic_error = true;
  const sim::CalibrationData d = sim::SimulateCalibration(sc);
  calib::RobotWorldHandEyeOptions o;
  o.estimate_kinematics = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(calib::SolveRobotWorldHandEye(d.session, o).rms_residual_m);
  }
}
BENCHMARK(BM_RobotWorldHandEyeWithKinematics)->Arg(80)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mocomp

BENCHMARK_MAIN();
