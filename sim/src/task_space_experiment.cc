#include "mocomp/sim/task_space_experiment.h"

#include <cmath>
#include <limits>
#include <random>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/sim/simulated_robot.h"

namespace mocomp::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Trapezoidal speed profile: position along the path (m) at time t since the start.
struct TrapezoidProfile {
  double distance_m, speed_mps, accel_mps2;
  double t_acc = 0.0, t_total = 0.0, v_peak = 0.0;

  TrapezoidProfile(double d, double v, double a) : distance_m(d), speed_mps(v), accel_mps2(a) {
    if (d <= v * v / a) {  // never reaches the speed: triangular
      t_acc = std::sqrt(d / a);
      v_peak = a * t_acc;
      t_total = 2.0 * t_acc;
    } else {
      t_acc = v / a;
      v_peak = v;
      t_total = 2.0 * t_acc + (d - v * t_acc) / v;
    }
  }

  double Position(double t) const {
    if (t <= 0.0) return 0.0;
    if (t >= t_total) return distance_m;
    if (t < t_acc) return 0.5 * accel_mps2 * t * t;
    const double t_dec = t_total - t_acc;
    if (t <= t_dec) return 0.5 * accel_mps2 * t_acc * t_acc + v_peak * (t - t_acc);
    const double r = t_total - t;
    return distance_m - 0.5 * accel_mps2 * r * r;
  }
};

}  // namespace

TaskSpaceScenario TaskSpaceScenario::Default() {
  TaskSpaceScenario s;
  // Four markers on a plate 0.1 m beyond the flange, not coplanar with its centre.
  s.robot_markers.markers = {
      {0.0, 0.0, 0.0}, {0.06, 0.0, 0.0}, {0.0, 0.08, 0.0}, {-0.05, -0.04, 0.02}};
  s.H_T_M = MakePose({0.0, 0.0, 0.10});
  // The OTS looks along +z of W; the base stands 1.6 m away, rotated 17 deg about z and
  // tilted so that W is not aligned with gravity.
  Pose W_T_B = Pose::Identity();
  W_T_B.linear() = (Eigen::AngleAxisd(17.0 * kDeg, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(-100.0 * kDeg, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  W_T_B.translation() << 0.15, 0.55, 1.9;
  s.W_T_B = W_T_B;
  s.q_start.resize(7);
  s.q_start << 10.0, 35.0, 0.0, -75.0, 0.0, 60.0, 0.0;
  s.q_start *= kDeg;
  return s;
}

bool TaskSpaceScenario::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  try {
    nominal_arm.Validate();
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  if (!NestedIsValid(errors, "errors", why) || !NestedIsValid(ots, "ots", why)) return false;
  if (robot_markers.markers.size() < 3) return fail("the robot body needs 3 or more markers");
  if (q_start.size() != nominal_arm.num_joints()) return fail("q_start has the wrong size");
  if (!nominal_arm.Chain().WithinLimits(q_start)) return fail("q_start is outside the limits");
  if (!(robot_rate_hz > 0.0) || physics_substeps < 1) {
    return fail("robot_rate_hz > 0 and physics_substeps >= 1 required");
  }
  if (!(joint_bandwidth_hz > 0.0 && joint_damping_ratio > 0.0 && joint_torque_gain >= 0.0 &&
        joint_integral_hz >= 0.0 && torque_sensor_noise_nm >= 0.0)) {
    return fail("joint controller tuning must be positive");
  }
  return true;
}

bool TaskSpaceExperimentOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!NestedIsValid(scenario, "scenario", why)) return false;
  if (!NestedIsValid(controller, "controller", why)) return false;
  if (!(distance_m > 0.0 && slow_speed_mps > 0.0 && fast_speed_mps > 0.0 && accel_mps2 > 0.0)) {
    return fail("distance, speeds and acceleration must be positive");
  }
  if (!(W_direction.norm() > 0.0) || !W_direction.allFinite()) {
    return fail("W_direction must be a non-zero vector");
  }
  if (!(settle_before_s >= 0.0 && hold_after_s > 0.0 && steady_window_s > 0.0 &&
        steady_window_s <= hold_after_s)) {
    return fail("0 < steady_window_s <= hold_after_s and settle_before_s >= 0 required");
  }
  if (!(settle_threshold_m > 0.0 && log_rate_hz > 0.0 && dropout_duration_s >= 0.0)) {
    return fail("settle_threshold_m, log_rate_hz > 0 and dropout_duration_s >= 0 required");
  }
  return true;
}

TaskSpaceRun RunTaskSpaceMove(const TaskSpaceExperimentOptions& o, double speed_mps,
                              bool use_observer) {
  ThrowUnlessValid(o, "TaskSpaceExperimentOptions");
  const TaskSpaceScenario& sc = o.scenario;
  const double dt = 1.0 / sc.robot_rate_hz;

  // The world (true arm, registration) is the same for every run of one seed; the noise
  // streams differ per run.
  const uint64_t run_id = (speed_mps == o.slow_speed_mps ? 0u : 2u) + (use_observer ? 1u : 0u);
  TaskSpaceControllerOptions copt = o.controller;
  copt.use_observer = use_observer;
  SimulatedRobot robot(sc, copt, o.seed, o.seed * 1000003u + 17u * run_id + 1u);
  const Pose W_T_M_des0 = robot.W_T_M_start_nominal();
  const Eigen::Vector3d W_dir = o.W_direction.normalized();
  const TrapezoidProfile profile(o.distance_m, speed_mps, o.accel_mps2);

  TaskSpaceRun run;
  TaskSpaceRunSummary& s = run.summary;
  s.speed_mps = speed_mps;
  s.observer = use_observer;
  s.motion_start_s = o.settle_before_s;
  s.motion_end_s = o.settle_before_s + profile.t_total;
  const double t_stop = s.motion_end_s + o.hold_after_s;
  const int64_t steps = static_cast<int64_t>(std::ceil(t_stop / dt));
  const int log_every =
      std::max(1, static_cast<int>(std::lround(sc.robot_rate_hz / o.log_rate_hz)));
  run.samples.reserve(static_cast<size_t>(steps / log_every + 2));

  double steady_sum_m = 0.0, steady_sum_rad = 0.0;
  int64_t steady_count = 0;
  double last_unsettled_s = -1.0;

  for (int64_t k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const bool dropped = t >= o.dropout_start_s && t < o.dropout_start_s + o.dropout_duration_s;
    const Pose& W_T_M_true = robot.Sense(t, dropped);

    // The commanded pose of the marker body.
    Pose W_T_M_des = W_T_M_des0;
    W_T_M_des.translation() += profile.Position(t - o.settle_before_s) * W_dir;

    // Errors of the true marker pose against the command.
    const Eigen::Vector3d e_p = W_T_M_true.translation() - W_T_M_des.translation();
    const Eigen::Vector3d e_r = LogSo3(W_T_M_true.linear() * W_T_M_des.linear().transpose());
    const double ep = e_p.norm(), er = e_r.norm();
    if (!std::isfinite(ep) || ep > 0.05) s.stable = false;
    if (t >= s.motion_start_s) {
      s.max_error_m = std::max(s.max_error_m, ep);
      s.max_error_rad = std::max(s.max_error_rad, er);
    }
    if (t >= t_stop - o.steady_window_s) {
      steady_sum_m += ep;
      steady_sum_rad += er;
      ++steady_count;
    }
    if (t >= s.motion_end_s && !(ep < o.settle_threshold_m)) last_unsettled_s = t;

    if (!s.stable) break;
    const TaskSpaceController::Command& cmd = robot.Act(t, W_T_M_des);
    if (k % log_every == 0) {
      TaskSpaceSample smp;
      smp.t_s = t;
      smp.W_p_des = W_T_M_des.translation();
      smp.W_p_true = W_T_M_true.translation();
      smp.W_e_p = e_p;
      smp.W_e_r = e_r;
      const Pose B_T_Bk = robot.controller().B_T_Bk_in_use();
      smp.B_xi_Bk.head<3>() = B_T_Bk.translation();
      smp.B_xi_Bk.tail<3>() = LogSo3(B_T_Bk.linear());
      smp.observer_holding = cmd.observer_holding;
      run.samples.push_back(smp);
    }
  }
  s.steady_error_m = steady_count ? steady_sum_m / steady_count : std::nan("");
  s.steady_error_rad = steady_count ? steady_sum_rad / steady_count : std::nan("");
  if (!s.stable || last_unsettled_s >= t_stop - dt) {
    s.settle_time_s = std::numeric_limits<double>::quiet_NaN();
  } else {
    s.settle_time_s = last_unsettled_s < 0.0 ? 0.0 : last_unsettled_s + dt - s.motion_end_s;
  }
  s.final_correction_m = robot.controller().B_T_Bk_in_use().translation().norm();
  s.ots_frames_accepted = robot.frames_accepted();
  s.ots_frames_lost = robot.frames_lost();
  return run;
}

TaskSpaceExperimentResult RunTaskSpaceExperiment(const TaskSpaceExperimentOptions& o) {
  TaskSpaceExperimentResult r;
  r.slow_no_observer = RunTaskSpaceMove(o, o.slow_speed_mps, false);
  r.slow_observer = RunTaskSpaceMove(o, o.slow_speed_mps, true);
  r.fast_no_observer = RunTaskSpaceMove(o, o.fast_speed_mps, false);
  r.fast_observer = RunTaskSpaceMove(o, o.fast_speed_mps, true);
  return r;
}

}  // namespace mocomp::sim
