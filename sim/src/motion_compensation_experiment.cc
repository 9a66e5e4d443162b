#include "mocomp/sim/motion_compensation_experiment.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/se3.h"
#include "mocomp/sim/simulated_robot.h"

namespace mocomp::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct ErrorAccumulator {
  double sum2 = 0.0, max = 0.0;
  int64_t n = 0;
  void Add(double e) {
    sum2 += e * e;
    max = std::max(max, e);
    ++n;
  }
  ErrorSummary Get(double scale) const {
    return {n ? scale * std::sqrt(sum2 / n) : 0.0, scale * max};
  }
};

}  // namespace

MotionCompensationScenario MotionCompensationScenario::Default() {
  MotionCompensationScenario s;
  TrackingScenario& t = s.target;
  // 50-150 mm on the dominant x axis, less on the others, +-15 deg (paper V.B, Fig. 6).
  t.hand_held.translation_amplitude_m = Eigen::Vector3d(0.075, 0.04, 0.03);
  t.hand_held.rotation_amplitude_rad = Eigen::Vector3d::Constant(15.0 / kDeg);
  t.hand_held.min_frequency_hz = 0.1;
  t.hand_held.max_frequency_hz = 0.5;
  // Partial occlusions down to one marker, no total blackout (times in motion time).
  t.phases = {{8.0, 11.0, {0, 1}}, {15.0, 17.0, {2}}, {21.0, 24.0, {1, 3}}};
  return s;
}

bool MotionCompensationScenario::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  std::string inner;
  if (!robot.IsValid(&inner)) return fail("robot: " + inner);
  if (!target.IsValid(&inner)) return fail("target: " + inner);
  if (!(settle_s >= 0.5 && ramp_in_s >= 0.0 && duration_s > 0.0)) {
    return fail("settle_s >= 0.5, ramp_in_s >= 0 and duration_s > 0 required");
  }
  if (!jump_m.allFinite()) return fail("jump_m must be finite");
  for (const SensorFault& f : faults) {
    if (!f.IsValid(&inner)) return fail(std::string("faults: ") + inner);
  }
  const double ratio = robot.robot_rate_hz / target.imu.rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) {
    return fail("the robot rate must be a multiple of the IMU rate");
  }
  return true;
}

bool MotionCompensationOptions::IsValid(std::string* why) const {
  std::string inner;
  if (!scenario.IsValid(&inner)) {
    if (why) *why = "scenario: " + inner;
    return false;
  }
  if (!controller.IsValid(&inner) || !compensator.IsValid(&inner)) {
    if (why) *why = inner;
    return false;
  }
  if (!(log_rate_hz > 0.0)) {
    if (why) *why = "log_rate_hz must be positive";
    return false;
  }
  return true;
}

TrackingScenario MotionCompensationScenario::Target() const {
  TrackingScenario t = target;
  t.seed = seed;
  t.ots_rate_hz = robot.ots.rate_hz;
  t.ots_latency_s = robot.ots.latency_s;
  return t;
}

MotionCompensationRun RunMotionCompensation(const MotionCompensationOptions& o,
                                            CompensationMode mode) {
  ThrowUnlessValid(o, "MotionCompensationOptions");
  const MotionCompensationScenario& sc = o.scenario;
  SimulatedRobot robot(sc.robot, o.controller, sc.seed, sc.seed * 1000003u + 7u);
  const double dt = robot.dt_s();

  // The target starts where the virtual tool of the resting robot points.
  TrackingScenario target_sc = sc.Target();
  target_sc.duration_s = sc.settle_s + sc.duration_s;
  const Pose& W_T_M0 = robot.Sense(0.0, false);
  target_sc.hand_held.W_T_O0 = W_T_M0 * Inverse(sc.O_T_M_des.At(-sc.settle_s));
  target_sc.breathing_motion.W_T_O0 = target_sc.hand_held.W_T_O0;
  target_sc.hand_held.start_s = sc.settle_s;
  target_sc.hand_held.ramp_s = sc.ramp_in_s;
  target_sc.trace_start_s = sc.settle_s;
  for (OcclusionPhase& p : target_sc.phases) {
    p.start_s += sc.settle_s;
    p.end_s += sc.settle_s;
  }
  TargetSensors target(target_sc);
  OtsImuEkf ekf(target.FilterOptions());

  MotionCompensatorOptions copt = o.compensator;
  copt.mode = mode;
  copt.supervisor.W_workspace_center = robot.W_T_M_start_nominal().translation();
  MotionCompensator compensator(copt);
  compensator.Reset(robot.W_T_M_start_nominal());

  const int imu_every =
      static_cast<int>(std::lround(sc.robot.robot_rate_hz / target_sc.imu.rate_hz));
  const double t_end = sc.settle_s + sc.duration_s;
  const int64_t steps = static_cast<int64_t>(std::floor(t_end / dt));
  const int log_every = std::max(1, static_cast<int>(std::lround(1.0 / (dt * o.log_rate_hz))));
  const Pose W_T_O0 = target_sc.hand_held.W_T_O0;
  const Pose O0_T_W = Inverse(W_T_O0);

  MotionCompensationRun run;
  MotionCompensationSummary& s = run.summary;
  run.samples.reserve(static_cast<size_t>(steps / log_every + 1));
  SensorFaultInjector faults(sc.faults, sc.settle_s, target_sc.ots_latency_s,
                             target_sc.ots_rate_hz);
  double next_frame_s = 0.0;
  int64_t signal_at_start = 0;
  const int64_t check_every = static_cast<int64_t>(std::lround(1.0 / dt));
  ErrorAccumulator tool_p, tool_r, ots_p, ots_r, final_p, estimate_p, command_p;
  Eigen::Vector3d motion_min = Eigen::Vector3d::Zero(), motion_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot_min = Eigen::Vector3d::Zero(), rot_max = Eigen::Vector3d::Zero();
  Vector6d last_twist = Vector6d::Zero();
  HoldReason last_reason = HoldReason::kNone;

  for (int64_t k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const double t_motion = t - sc.settle_s;
    const Pose& W_T_M_true = robot.Sense(t, false);
    const Pose W_T_O_true = target.motion().W_T_O(t);
    // Where the virtual tool puts the target.
    const Pose M_T_O_des = Inverse(sc.O_T_M_des.At(t_motion));
    const Pose tool = W_T_M_true * M_T_O_des;

    if (k % imu_every == 0) {
      ImuSample imu = target.Imu(t);
      if (faults.Imu(t, &imu)) ekf.AddImu(imu);
    }
    if (t + 1e-12 >= next_frame_s) {
      next_frame_s += 1.0 / target_sc.ots_rate_hz;
      OtsFrame f = target.Frame(t);
      if (t_motion >= sc.blackout_start_s &&
          t_motion < sc.blackout_start_s + sc.blackout_duration_s) {
        f.num_markers = 0;
      }
      if (t_motion >= sc.jump_start_s && t_motion < sc.jump_start_s + sc.jump_duration_s) {
        for (int m = 0; m < f.num_markers; ++m) f.markers[m].W_p += sc.jump_m;
      }
      // The paper's measure: the tool against the target as the OTS sees it, same instant.
      const PointSetFitResult fit =
          FitPointSet(target_sc.target, f.markers.data(), f.num_markers, target_sc.quality_min);
      // Frames with a reflection among their markers (fit residual above 1 mm) are left out.
      if (fit.ok && fit.rms_residual_m < 1e-3 && t_motion >= 0.0) {
        const PoseDistance d = Distance(fit.W_T_body, tool);
        ots_p.Add(d.translation_m);
        ots_r.Add(d.rotation_rad);
      }
      faults.Frame(f);
    }
    faults.DeliverDue(t, [&ekf](const OtsFrame& f) { ekf.AddOtsFrame(f); });
    if (k % check_every == 0 && o.each_second) o.each_second(t);
    if (k % check_every == 0 && ekf.initialised()) {
      const auto& P = ekf.covariance();
      const double scale = P.cwiseAbs().maxCoeff();
      const Eigen::SelfAdjointEigenSolver<Matrix21d> eig(P, Eigen::EigenvaluesOnly);
      // The states a model does not estimate have zero rows; the others must be positive.
      if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale ||
          eig.eigenvalues().minCoeff() < -1e-12 * scale) {
        s.covariance_ok = false;
      }
    }

    TargetEstimate estimate = TargetEstimateFromEkf(ekf);
    estimate.age_s = ekf.initialised() ? t - ekf.time_s() : 0.0;
    // A known desired trajectory is taken as far ahead as the compensator predicts the target.
    const Pose& cmd = compensator.Step(
        dt, estimate, sc.O_T_M_des.At(t_motion + compensator.prediction_horizon_s()));
    const SafetySupervisor& sup = compensator.supervisor();
    if (!sc.faults.empty()) {
      const SensorFault& f0 = sc.faults[0];
      const int64_t signal =
          SensorFaultInjector::DetectionSignal(f0.kind, ekf.counters(), sup.holding());
      // The signal as it was in the last cycle before the fault began.
      if (t_motion < f0.start_s) signal_at_start = signal;
      const bool fault_started = t_motion >= f0.start_s;
      if (fault_started && std::isnan(s.fault_detected_after_s) && signal > signal_at_start &&
          t_motion <= f0.start_s + f0.duration_s + 1.0) {
        s.fault_detected_after_s = t_motion - f0.start_s;
      }
    }
    if (sup.reason() != last_reason && sup.reason() != HoldReason::kNone &&
        t_motion >= -sc.settle_s + 1.0) {
      s.hold_reasons.push_back(HoldReasonName(sup.reason()));
      s.hold_reason_times_s.push_back(t_motion);
    }
    last_reason = sup.reason();
    const TaskSpaceController::Command& joint_cmd = robot.Act(t, cmd);

    // Statistics from the start of the motion.
    const PoseDistance e = Distance(W_T_O_true, tool);
    if (!std::isfinite(e.translation_m) || e.translation_m > 0.5) s.stable = false;
    if (t_motion >= 0.0) {
      tool_p.Add(e.translation_m);
      tool_r.Add(e.rotation_rad);
      if (sup.holding()) s.hold_time_s += dt;
      if (estimate.initialised) {
        const Pose W_T_O_at_estimate = target.motion().W_T_O(ekf.time_s());
        estimate_p.Add((estimate.W_T_O.translation() - W_T_O_at_estimate.translation()).norm());
      }
      command_p.Add(Distance(W_T_O_true, cmd * M_T_O_des).translation_m);
      if (t_motion >= sc.duration_s - 0.5) final_p.Add(e.translation_m);
      const Pose rel = O0_T_W * W_T_O_true;
      const Eigen::Vector3d W_d = W_T_O_true.translation() - W_T_O0.translation();
      const Eigen::Vector3d r = LogSo3(rel.linear());
      motion_min = motion_min.cwiseMin(W_d);
      motion_max = motion_max.cwiseMax(W_d);
      rot_min = rot_min.cwiseMin(r);
      rot_max = rot_max.cwiseMax(r);
      const Vector6d& V = sup.twist();
      s.max_command_speed_mps = std::max(s.max_command_speed_mps, V.head<3>().norm());
      s.max_command_accel_mps2 =
          std::max(s.max_command_accel_mps2, (V.head<3>() - last_twist.head<3>()).norm() / dt);
      s.max_joint_speed_radps =
          std::max(s.max_joint_speed_radps, joint_cmd.qd_d.cwiseAbs().maxCoeff());
    }
    last_twist = sup.twist();
    if (k % log_every == 0) {
      MotionCompensationSample smp;
      smp.t_s = t;
      smp.W_p_motion = W_T_O_true.translation() - W_T_O0.translation();
      smp.W_r_motion = LogSo3(W_T_O_true.linear() * W_T_O0.linear().transpose());
      smp.W_e_p = tool.translation() - W_T_O_true.translation();
      smp.W_e_r = LogSo3(tool.linear() * W_T_O_true.linear().transpose());
      const Pose B_T_Bk = robot.controller().B_T_Bk_in_use();
      smp.B_xi_Bk.head<3>() = B_T_Bk.translation();
      smp.B_xi_Bk.tail<3>() = LogSo3(B_T_Bk.linear());
      smp.holding = sup.holding();
      run.samples.push_back(smp);
    }
    if (!s.stable) break;
  }
  s.tool_error_mm = tool_p.Get(1e3);
  s.tool_error_deg = tool_r.Get(kDeg);
  s.ots_error_mm = ots_p.Get(1e3);
  s.ots_error_deg = ots_r.Get(kDeg);
  s.estimate_error_mm = estimate_p.Get(1e3);
  s.command_error_mm = command_p.Get(1e3);
  s.final_error_mm = final_p.Get(1e3).max;
  s.motion_range_mm = 1e3 * (motion_max - motion_min).maxCoeff();
  s.motion_range_deg = kDeg * (rot_max - rot_min).maxCoeff();
  s.holds = compensator.supervisor().holds();
  return run;
}

}  // namespace mocomp::sim
