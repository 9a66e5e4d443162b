// The real-time cost of the task-space loop at 3 kHz: Bullet step of the flexible-joint arm,
// the robot's joint controller, one IK step and the displacement observer.
//
//   build/bench/closed_loop_bench
//
// The real-time factor is (1 / 3000 s) / (time per cycle); counters report it.
#include <benchmark/benchmark.h>

#include "mocomp/core/displacement_observer.h"
#include "mocomp/core/se3.h"
#include "mocomp/core/task_space_controller.h"
#include "mocomp/sim/joint_controller.h"
#include "mocomp/sim/sea_arm.h"
#include "mocomp/sim/task_space_experiment.h"

namespace mocomp {
namespace {

constexpr double kDt = 1.0 / 3000.0;

void SetRealTimeFactor(benchmark::State& state) {
  state.counters["real_time_factor"] = benchmark::Counter(
      kDt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SeaArmStep(benchmark::State& state) {
  const sim::TaskSpaceScenario sc = sim::TaskSpaceScenario::Default();
  sim::SeaArm arm(sc.nominal_arm, sc.q_start, kDt, sc.physics_substeps);
  sim::JointController c(sc.nominal_arm, sim::JointControllerGains::Tuned(sc.nominal_arm), kDt);
  const JointVector zero = JointVector::Zero(7);
  for (auto _ : state) {
    arm.Step(c.Update(sc.q_start, zero, arm.theta(), arm.theta_dot(), arm.tau()));
    benchmark::DoNotOptimize(arm.q().data());
  }
}
BENCHMARK(BM_SeaArmStep);

void BM_DifferentialIkStep(benchmark::State& state) {
  const sim::TaskSpaceScenario sc = sim::TaskSpaceScenario::Default();
  const SerialChain chain = sc.nominal_arm.Chain();
  DifferentialIk ik(chain, DifferentialIkOptions());
  ik.Reset(sc.q_start);
  Pose target = chain.ForwardKinematics(sc.q_start);
  for (auto _ : state) {
    target.translation().y() += 0.1 * kDt;
    benchmark::DoNotOptimize(ik.Step(target, sc.q_start, kDt));
  }
}
BENCHMARK(BM_DifferentialIkStep);

void BM_DisplacementObserverCycle(benchmark::State& state) {
  // One robot cycle (state into the history, low-pass step) plus one OTS frame every 50.
  const sim::TaskSpaceScenario sc = sim::TaskSpaceScenario::Default();
  const SerialChain chain = sc.nominal_arm.Chain();
  DisplacementObserver obs(chain, sc.W_T_B, sc.H_T_M, DisplacementObserverOptions());
  const Pose W_T_M = sc.W_T_B * chain.ForwardKinematics(sc.q_start) * sc.H_T_M;
  double t = 0.0;
  int k = 0;
  for (auto _ : state) {
    obs.AddRobotState(t, sc.q_start);
    if (++k % 50 == 0) obs.AddMarkerFrame(t, W_T_M);
    obs.Step(t, kDt);
    benchmark::DoNotOptimize(obs.B_T_Bk().data());
    t += kDt;
  }
}
BENCHMARK(BM_DisplacementObserverCycle);

void BM_ClosedLoopCycle(benchmark::State& state) {
  // Everything one simulated robot cycle costs: Bullet, joint controller, IK, observer.
  const sim::TaskSpaceScenario sc = sim::TaskSpaceScenario::Default();
  const SerialChain chain = sc.nominal_arm.Chain();
  sim::SeaArm arm(sc.nominal_arm, sc.q_start, kDt, sc.physics_substeps);
  sim::JointController jc(sc.nominal_arm, sim::JointControllerGains::Tuned(sc.nominal_arm), kDt);
  TaskSpaceController tsc(chain, sc.W_T_B, sc.H_T_M, sc.q_start, TaskSpaceControllerOptions());
  const JointVector K = sc.nominal_arm.Stiffness();
  Pose W_T_M_des = sc.W_T_B * chain.ForwardKinematics(sc.q_start) * sc.H_T_M;
  double t = 0.0;
  int k = 0;
  for (auto _ : state) {
    const JointVector q_hat = arm.theta() - arm.tau().cwiseQuotient(K);
    if (++k % 50 == 0) {
      tsc.AddMarkerFrame(t, sc.W_T_B * chain.ForwardKinematics(arm.q()) * sc.H_T_M);
    }
    W_T_M_des.translation().y() += 0.01 * kDt;
    const auto& cmd = tsc.Step(t, kDt, q_hat, W_T_M_des);
    arm.Step(jc.Update(cmd.q_d, cmd.qd_d, arm.theta(), arm.theta_dot(), arm.tau()));
    t += kDt;
  }
  SetRealTimeFactor(state);
}
BENCHMARK(BM_ClosedLoopCycle);

void BM_TaskSpaceExperimentFastMove(benchmark::State& state) {
  // The whole fast move of Fig. 4 (6.1 s simulated), including the OTS model and logging.
  sim::TaskSpaceExperimentOptions o;
  double sim_s = 0.0;
  for (auto _ : state) {
    const sim::TaskSpaceRunSummary s = sim::RunTaskSpaceMove(o, o.fast_speed_mps, true).summary;
    sim_s = s.motion_end_s + o.hold_after_s;
    benchmark::DoNotOptimize(s);
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      sim_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TaskSpaceExperimentFastMove)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mocomp

BENCHMARK_MAIN();
