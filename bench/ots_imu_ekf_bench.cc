// Cost of the OTS/IMU EKF (issue 3 targets: prediction < 2 us, 4-marker update < 10 us, a
// delayed update that re-propagates 30 ms < 40 us) and of `mocomp estimate` on one hour of
// 500 Hz IMU + 60 Hz OTS data, file reading included (< 10 s), and with its outputs written.
//
//   build/bench/ots_imu_ekf_bench
#include <filesystem>

#include <benchmark/benchmark.h>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/io/estimate_writer.h"
#include "mocomp/io/session_io.h"
#include "mocomp/offline/tracking_replay.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp {
namespace {

// Every benchmark runs with the paper's model (argument 0: the IMU as input), with the
// acceleration as a state (1), where each IMU sample is also a 3-D accelerometer update, and
// with the jerk as a state too (2: 21 error states, the simulated default). A second argument,
// where there is one, turns on the process and marker noise matched to the innovations as
// recordings have it (1: io::RecordingFilterOptions's time constant).
AccelerationModel ModelOf(const benchmark::State& state) {
  switch (state.range(0)) {
    case 1:
      return AccelerationModel::kStateWithJerkPrior;
    case 2:
      return AccelerationModel::kStateWithSnapPrior;
    default:
      return AccelerationModel::kImuInput;
  }
}

// A filter that has run on 3 s of the default simulated session, and that session.
struct Warm {
  TrackingSession session;
  std::unique_ptr<OtsImuEkf> ekf;
  size_t next_imu = 0, next_ots = 0;

  explicit Warm(AccelerationModel model, const std::vector<MotionPrior>& bank = {},
                bool adaptive = false) {
    sim::TrackingScenario sc = sim::TrackingScenario::Default();
    sc.duration_s = 20.0;
    sc.phases.clear();
    sc.filter_motion.acceleration_model = model;
    sc.filter_motion.motion_bank = bank;
    if (adaptive) sc.filter_motion.process_noise = io::RecordingFilterOptions().process_noise;
    session = sim::SimulateTrackingSession(sc);
    // The benchmarks feed frames that do not fit the state; the gate must not skip the work.
    session.filter.gate_chi2 = 1e12;
    ekf = std::make_unique<OtsImuEkf>(session.filter);
    while (next_imu < session.imu.size() && session.imu[next_imu].t_s < 3.0) Step();
  }
  void Step() {
    while (next_ots < session.ots.size() &&
           session.ots[next_ots].t_rx_s <= session.imu[next_imu].t_s) {
      ekf->AddOtsFrame(session.ots[next_ots++]);
    }
    ekf->AddImu(session.imu[next_imu++]);
  }
};

void BM_EkfImuPrediction(benchmark::State& state) {
  Warm w(ModelOf(state), {}, state.range(1) != 0);
  ImuSample s = w.session.imu[w.next_imu];
  for (auto _ : state) {
    s.t_s += 0.002;
    benchmark::DoNotOptimize(w.ekf->AddImu(s));
  }
}
BENCHMARK(BM_EkfImuPrediction)->ArgsProduct({{0, 1, 2}, {0, 1}});

// A motion bank of the first N of the paper's model, the acceleration state (jerk 30) and the
// jerk state (snap 3): every member predicts, and the output is their mixture.
std::vector<MotionPrior> Bank(const benchmark::State& state) {
  const std::vector<MotionPrior> all = {{AccelerationModel::kImuInput, 0.0},
                                        {AccelerationModel::kStateWithJerkPrior, 30.0},
                                        {AccelerationModel::kStateWithSnapPrior, 3.0}};
  return {all.begin(), all.begin() + state.range(0)};
}

void BM_EkfImuPredictionWithBank(benchmark::State& state) {
  Warm w(AccelerationModel::kImuInput, Bank(state));
  ImuSample s = w.session.imu[w.next_imu];
  for (auto _ : state) {
    s.t_s += 0.002;
    benchmark::DoNotOptimize(w.ekf->AddImu(s));
  }
}
BENCHMARK(BM_EkfImuPredictionWithBank)->DenseRange(2, 3);

// A frame at the newest IMU time (no latency): the update of 4 markers alone.
void BM_EkfFourMarkerUpdate(benchmark::State& state) {
  Warm w(ModelOf(state), {}, state.range(1) != 0);
  OtsImuEkfOptions o = w.session.filter;
  o.ots.latency_s = 0.0;
  OtsImuEkf ekf(o);
  ImuSample s = w.session.imu[0];
  OtsFrame f = w.session.ots[0];
  ekf.AddImu(s);
  f.t_rx_s = s.t_s;
  ekf.AddOtsFrame(f);
  for (auto _ : state) {
    state.PauseTiming();
    s.t_s += 0.002;
    ekf.AddImu(s);
    f.t_rx_s = s.t_s;
    state.ResumeTiming();
    if (ekf.AddOtsFrame(f) != FrameResult::kFused) state.SkipWithError("frame not fused");
  }
}
BENCHMARK(BM_EkfFourMarkerUpdate)->ArgsProduct({{0, 1, 2}, {0, 1}});

// A frame 30 ms old: split the IMU interval, update, re-propagate 15 IMU steps.
void BM_EkfDelayedUpdate30ms(benchmark::State& state) {
  Warm w(ModelOf(state));
  ImuSample s = w.session.imu[w.next_imu];
  OtsFrame f = w.session.ots[w.next_ots];
  for (int k = 0; k < 20; ++k) {
    s.t_s += 0.002;
    w.ekf->AddImu(s);
  }
  for (auto _ : state) {
    state.PauseTiming();
    s.t_s += 1.0 / 60.0;  // keep the frames in order and 30 ms old
    for (double t = s.t_s - 1.0 / 60.0 + 0.002; t <= s.t_s + 1e-9; t += 0.002) {
      ImuSample x = s;
      x.t_s = t;
      w.ekf->AddImu(x);
    }
    f.t_rx_s = w.ekf->time_s();  // physical time = now - 30 ms
    state.ResumeTiming();
    if (w.ekf->AddOtsFrame(f) != FrameResult::kFused) state.SkipWithError("frame not fused");
  }
}
BENCHMARK(BM_EkfDelayedUpdate30ms)->DenseRange(0, 2);

std::string HourDir(const benchmark::State& state) {
  return (std::filesystem::temp_directory_path() /
          (std::string("mocomp_bench_hour_") + AccelerationModelName(ModelOf(state))))
      .string();
}

void BM_EstimateOneHourFromFiles(benchmark::State& state) {
  const std::string dir = HourDir(state);
  if (!std::filesystem::exists(dir + "/imu.csv")) {
    sim::TrackingScenario sc = sim::TrackingScenario::Default();
    sc.duration_s = 3600.0;
    sc.filter_motion.acceleration_model = ModelOf(state);
    io::WriteSession(dir, sim::SimulateTrackingSession(sc));
  }
  for (auto _ : state) {
    const TrackingSession s = io::ReadSession(dir, /*read_truth=*/false);
    benchmark::DoNotOptimize(ReplayTracking(s, TrackingMode::kTight).t_s.size());
  }
}
BENCHMARK(BM_EstimateOneHourFromFiles)->DenseRange(0, 2)->Unit(benchmark::kSecond)->Iterations(1);

// The whole `mocomp estimate` command: as above, its outputs (the TUM trajectory and the CSV of
// states at 500 Hz, 0.6 GB of text) written on a second thread while the filter runs, with the
// simulated default model.
void BM_EstimateCommandOneHour(benchmark::State& state) {
  const std::string dir = HourDir(state);
  if (!std::filesystem::exists(dir + "/imu.csv"))
    state.SkipWithError("run BM_EstimateOneHourFromFiles first");
  const std::string out =
      (std::filesystem::temp_directory_path() / "mocomp_bench_estimate").string();
  for (auto _ : state) {
    const TrackingSession s = io::ReadSession(dir, /*read_truth=*/false);
    benchmark::DoNotOptimize(io::WriteEstimateFiles(TrackingMode::kTight, out + ".tum",
                                                    out + ".csv",
                                                    ReplayInPieces(s, TrackingMode::kTight))
                                 .rows);
  }
  for (const char* suffix : {".tum", ".csv", "_nis.csv", "_counters.csv"})
    std::filesystem::remove(out + suffix);
}
BENCHMARK(BM_EstimateCommandOneHour)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

void BM_ReadOneHourSession(benchmark::State& state) {
  const std::string dir = HourDir(state);
  if (!std::filesystem::exists(dir + "/imu.csv"))
    state.SkipWithError("run BM_EstimateOneHour first");
  for (auto _ : state) benchmark::DoNotOptimize(io::ReadSession(dir, false).imu.size());
}
BENCHMARK(BM_ReadOneHourSession)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace mocomp

BENCHMARK_MAIN();
