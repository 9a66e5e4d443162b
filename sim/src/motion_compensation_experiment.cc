#include "mocomp/sim/motion_compensation_experiment.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>

#include "mocomp/core/check.h"
#include "mocomp/core/imu_rate_compensator.h"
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
  if (!NestedIsValid(robot, "robot", why) || !NestedIsValid(target, "target", why)) return false;
  if (!(settle_s >= 0.5 && ramp_in_s >= 0.0 && duration_s > 0.0)) {
    return fail("settle_s >= 0.5, ramp_in_s >= 0 and duration_s > 0 required");
  }
  if (!jump_m.allFinite()) return fail("jump_m must be finite");
  for (const SensorFault& f : faults) {
    if (!NestedIsValid(f, "faults", why)) return false;
  }
  const double ratio = robot.robot_rate_hz / target.imu.rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) {
    return fail("the robot rate must be a multiple of the IMU rate");
  }
  return true;
}

bool MotionCompensationOptions::IsValid(std::string* why) const {
  if (!NestedIsValid(scenario, "scenario", why)) return false;
  if (!NestedIsValid(controller, "controller", why) ||
      !NestedIsValid(compensator, "compensator", why)) {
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
  static_cast<OtsStream&>(t.ots) = robot.ots;  // one OTS sees both bodies
  return t;
}

namespace {

// The target's scenario of a run: its motion starts where the virtual tool of the resting robot
// points, its times shifted by settle_s.
TrackingScenario PlacedTarget(const MotionCompensationScenario& sc, const Pose& W_T_M0) {
  TrackingScenario t = sc.Target();
  t.duration_s = sc.settle_s + sc.duration_s;
  t.hand_held.W_T_O0 = W_T_M0 * Inverse(sc.O_T_M_des.At(-sc.settle_s));
  t.breathing_motion.W_T_O0 = t.hand_held.W_T_O0;
  t.hand_held.start_s = sc.settle_s;
  t.hand_held.ramp_s = sc.ramp_in_s;
  t.trace_start_s = sc.settle_s;
  for (OcclusionPhase& p : t.phases) {
    p.start_s += sc.settle_s;
    p.end_s += sc.settle_s;
  }
  return t;
}

MotionCompensatorOptions CompensatorFor(const MotionCompensationOptions& o, CompensationMode mode,
                                        const Pose& W_T_M_start) {
  MotionCompensatorOptions c = o.compensator;
  c.mode = mode;
  c.supervisor.W_workspace_center = W_T_M_start.translation();
  return c;
}

// The command of every robot cycle when it comes once per IMU sample: continued between samples
// (ExtrapolateCommand), with the command's velocity and acceleration from sample to sample.
struct ImuRateCommand {
  Pose prev = Pose::Identity(), last = Pose::Identity();
  double t_prev_s = 0.0, t_last_s = 0.0;
  int received = 0;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  double speed_mps = 0.0, accel_mps2 = 0.0;

  void Take(double t_s, const Pose& W_T_M) {
    prev = last;
    t_prev_s = t_last_s;
    last = W_T_M;
    t_last_s = t_s;
    if (++received >= 2 && t_last_s > t_prev_s) {
      const double dt = t_last_s - t_prev_s;
      const Eigen::Vector3d v_new = (last.translation() - prev.translation()) / dt;
      speed_mps = v_new.norm();
      accel_mps2 = received >= 3 ? (v_new - v).norm() / dt : 0.0;
      v = v_new;
    }
  }
  Pose At(double t_s, const Pose& before_any) const {
    if (received == 0) return before_any;
    if (received == 1) return last;
    return ExtrapolateCommand(prev, t_prev_s, last, t_last_s, t_s);
  }
};

double WholeNanoseconds(double t_s) { return 1e-9 * static_cast<double>(std::llround(t_s * 1e9)); }

// The desired relative pose of a run with one command per IMU sample: its target side (a server)
// holds one pose, not a trajectory.
Pose ConstantDesiredPose(const MotionCompensationScenario& sc) {
  MOCOMP_THROW_UNLESS(sc.O_T_M_des.poses().size() == 1,
                      "one command per IMU sample needs a constant O_T_M_des");
  return sc.O_T_M_des.At(0.0);
}

}  // namespace

LiveCompensationSetup LiveCompensationSetupFor(const MotionCompensationOptions& o,
                                               CompensationMode mode) {
  ThrowUnlessValid(o, "MotionCompensationOptions");
  const MotionCompensationScenario& sc = o.scenario;
  const Pose O_T_M_des = ConstantDesiredPose(sc);
  SimulatedRobot robot(sc.robot, o.controller, sc.seed, sc.seed * 1000003u + 7u);
  const TrackingScenario target_sc = PlacedTarget(sc, robot.Sense(0.0, false));
  LiveCompensationSetup setup;
  setup.filter = TargetSensors(target_sc).FilterOptions();
  setup.compensator = CompensatorFor(o, mode, robot.W_T_M_start_nominal());
  setup.O_T_M_des = O_T_M_des;
  return setup;
}

MotionCompensationRun RunMotionCompensation(const MotionCompensationOptions& o,
                                            CompensationMode mode) {
  if (!o.command_per_imu_sample) return RunMotionCompensation(o, mode, nullptr);
  const LiveCompensationSetup setup = LiveCompensationSetupFor(o, mode);
  InProcessCompensationLink link(setup.filter, setup.compensator, setup.O_T_M_des);
  return RunMotionCompensation(o, mode, &link);
}

MotionCompensationRun RunMotionCompensation(const MotionCompensationOptions& o,
                                            CompensationMode mode, CompensationLink* link) {
  ThrowUnlessValid(o, "MotionCompensationOptions");
  const MotionCompensationScenario& sc = o.scenario;
  SimulatedRobot robot(sc.robot, o.controller, sc.seed, sc.seed * 1000003u + 7u);
  const double dt = robot.dt_s();

  const Pose& W_T_M0 = robot.Sense(0.0, false);
  const TrackingScenario target_sc = PlacedTarget(sc, W_T_M0);
  TargetSensors target(target_sc);
  // Per robot cycle: the EKF and the compensator here. Per IMU sample: behind the link.
  std::optional<OtsImuEkf> ekf;
  std::optional<MotionCompensator> compensator;
  if (!link) {
    ekf.emplace(target.FilterOptions());
    compensator.emplace(CompensatorFor(o, mode, robot.W_T_M_start_nominal()));
    compensator->Reset(robot.W_T_M_start_nominal());
  }
  const OtsImuEkf* filter = link ? link->filter() : &*ekf;
  if (link) {
    ConstantDesiredPose(sc);
    MOCOMP_THROW_UNLESS(filter || sc.faults.empty(),
                        "faults need the filter in this process (their detection reads its "
                        "counters)");
    link->Start(0.0, robot.W_T_M_start_nominal());
  }
  CompensationReply reply;
  double reply_t_s = 0.0;
  ImuRateCommand imu_rate;
  int64_t link_holds = 0;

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
  SensorFaultInjector faults(sc.faults, sc.settle_s, target_sc.ots);
  double next_frame_s = 0.0;
  int64_t signal_at_start = 0;
  const int64_t check_every = static_cast<int64_t>(std::lround(1.0 / dt));
  ErrorAccumulator tool_p, tool_r, ots_p, ots_r, final_p, estimate_p, command_p;
  Eigen::Vector3d motion_min = Eigen::Vector3d::Zero(), motion_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot_min = Eigen::Vector3d::Zero(), rot_max = Eigen::Vector3d::Zero();
  Vector6d last_twist = Vector6d::Zero();
  std::string last_reason;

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
      if (faults.Imu(t, &imu)) {
        if (!link) {
          ekf->AddImu(imu);
        } else {
          // Whole nanoseconds, the stamps' resolution on the wire and in session files: a
          // link in this process and one over OpenIGTLink see the same times, bit for bit.
          imu.t_s = WholeNanoseconds(imu.t_s);
          const bool was_holding = reply.holding;
          reply = link->Imu(imu);
          reply_t_s = imu.t_s;
          if (reply.holding && !was_holding) ++link_holds;
          if (reply.has_command) imu_rate.Take(imu.t_s, reply.W_T_M_cmd);
        }
      }
    }
    if (t + 1e-12 >= next_frame_s) {
      next_frame_s += 1.0 / target_sc.ots.rate_hz;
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
          FitPointSet(target_sc.target, f.markers.data(), f.num_markers, target_sc.ots.quality_min);
      // Frames with a reflection among their markers (fit residual above 1 mm) are left out.
      if (fit.ok && fit.rms_residual_m < 1e-3 && t_motion >= 0.0) {
        const PoseDistance d = Distance(fit.W_T_body, tool);
        ots_p.Add(d.translation_m);
        ots_r.Add(d.rotation_rad);
      }
      faults.Frame(f);
    }
    faults.DeliverDue(t, [&](const OtsFrame& f) {
      if (link) {
        OtsFrame g = f;
        g.t_rx_s = WholeNanoseconds(f.t_rx_s);
        link->Frame(g);
      } else {
        ekf->AddOtsFrame(f);
      }
    });
    if (k % check_every == 0 && o.each_second) o.each_second(t);
    if (k % check_every == 0 && filter && filter->initialised()) {
      const auto& P = filter->covariance();
      const double scale = P.cwiseAbs().maxCoeff();
      const Eigen::SelfAdjointEigenSolver<Matrix21d> eig(P, Eigen::EigenvaluesOnly);
      // The states a model does not estimate have zero rows; the others must be positive.
      if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale ||
          eig.eigenvalues().minCoeff() < -1e-12 * scale) {
        s.covariance_ok = false;
      }
    }

    Pose cmd;
    bool holding = false, has_estimate = false;
    const char* reason = "";
    Pose W_T_O_estimate;
    double estimate_t_s = 0.0;
    if (!link) {
      TargetEstimate estimate = TargetEstimateFromEkf(*ekf);
      estimate.age_s = ekf->initialised() ? t - ekf->time_s() : 0.0;
      // A known desired trajectory is taken as far ahead as the compensator predicts the target.
      cmd = compensator->Step(dt, estimate,
                              sc.O_T_M_des.At(t_motion + compensator->prediction_horizon_s()));
      const SafetySupervisor& sup = compensator->supervisor();
      holding = sup.holding();
      if (holding) reason = HoldReasonName(sup.reason());
      has_estimate = estimate.initialised;
      W_T_O_estimate = estimate.W_T_O;
      estimate_t_s = ekf->time_s();
    } else {
      cmd = imu_rate.At(t, robot.W_T_M_start_nominal());
      holding = reply.holding;
      reason = reply.hold_reason.c_str();
      has_estimate = reply.has_estimate;
      W_T_O_estimate = reply.W_T_O;
      estimate_t_s = reply_t_s;
    }
    if (!sc.faults.empty()) {
      const SensorFault& f0 = sc.faults[0];
      const int64_t signal =
          SensorFaultInjector::DetectionSignal(f0.kind, filter->counters(), holding);
      // The signal as it was in the last cycle before the fault began.
      if (t_motion < f0.start_s) signal_at_start = signal;
      const bool fault_started = t_motion >= f0.start_s;
      if (fault_started && std::isnan(s.fault_detected_after_s) && signal > signal_at_start &&
          t_motion <= f0.start_s + f0.duration_s + 1.0) {
        s.fault_detected_after_s = t_motion - f0.start_s;
      }
    }
    if (last_reason != reason && *reason != '\0' && t_motion >= -sc.settle_s + 1.0) {
      s.hold_reasons.push_back(reason);
      s.hold_reason_times_s.push_back(t_motion);
    }
    last_reason = reason;
    const TaskSpaceController::Command& joint_cmd = robot.Act(t, cmd);

    // Statistics from the start of the motion.
    const PoseDistance e = Distance(W_T_O_true, tool);
    if (!std::isfinite(e.translation_m) || e.translation_m > 0.5) s.stable = false;
    if (t_motion >= 0.0) {
      tool_p.Add(e.translation_m);
      tool_r.Add(e.rotation_rad);
      if (holding) s.hold_time_s += dt;
      if (has_estimate) {
        const Pose W_T_O_at_estimate = target.motion().W_T_O(estimate_t_s);
        estimate_p.Add((W_T_O_estimate.translation() - W_T_O_at_estimate.translation()).norm());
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
      if (!link) {
        const Vector6d& V = compensator->supervisor().twist();
        s.max_command_speed_mps = std::max(s.max_command_speed_mps, V.head<3>().norm());
        s.max_command_accel_mps2 =
            std::max(s.max_command_accel_mps2, (V.head<3>() - last_twist.head<3>()).norm() / dt);
      } else {
        s.max_command_speed_mps = std::max(s.max_command_speed_mps, imu_rate.speed_mps);
        s.max_command_accel_mps2 = std::max(s.max_command_accel_mps2, imu_rate.accel_mps2);
      }
      s.max_joint_speed_radps =
          std::max(s.max_joint_speed_radps, joint_cmd.qd_d.cwiseAbs().maxCoeff());
    }
    if (!link) last_twist = compensator->supervisor().twist();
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
      smp.holding = holding;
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
  s.holds = link ? link_holds : compensator->supervisor().holds();
  return run;
}

}  // namespace mocomp::sim
