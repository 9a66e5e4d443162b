#include "mocomp/sim/task_space_experiment.h"

#include <cmath>
#include <deque>
#include <limits>
#include <random>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/sim/sea_arm.h"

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

struct PendingFrame {
  double t_rx_s;
  Pose W_T_M;
};

}  // namespace

TaskSpaceScenario TaskSpaceScenario::Default() {
  TaskSpaceScenario s;
  // Four markers on a plate 0.1 m beyond the flange, not coplanar with its centre.
  s.robot_markers.markers = {{0.0, 0.0, 0.0}, {0.06, 0.0, 0.0}, {0.0, 0.08, 0.0},
                             {-0.05, -0.04, 0.02}};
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
  std::string inner;
  if (!errors.IsValid(&inner)) return fail("errors: " + inner);
  if (!ots.IsValid(&inner)) return fail("ots: " + inner);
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
  std::string inner;
  if (!scenario.IsValid(&inner)) return fail("scenario: " + inner);
  if (!controller.IsValid(&inner)) return fail("controller: " + inner);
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

  // The world: the same true arm and registration for every run of one seed.
  std::mt19937_64 world_rng(o.seed);
  const ArmModel& nominal = sc.nominal_arm;
  const ArmModel truth = sc.perfect_model ? nominal : PerturbArm(nominal, sc.errors, &world_rng);
  const SerialChain chain_nominal = nominal.Chain();
  const SerialChain chain_true = truth.Chain();
  const JointVector K_nom = nominal.Stiffness();

  // The registration the robot knows: calibrated at the start pose, up to a small residual.
  // At rest the measured link position is off by the stiffness error times the gravity load.
  const JointVector g0 = GravityModel(truth).Torques(sc.q_start);
  const JointVector q_hat0 =
      sc.q_start + g0.cwiseQuotient(truth.Stiffness()) - g0.cwiseQuotient(K_nom);
  Pose W_T_B_nom = sc.W_T_B, H_T_M_nom = sc.H_T_M;
  if (!sc.perfect_model) {
    const Pose W_T_M0 = sc.W_T_B * chain_true.ForwardKinematics(sc.q_start) * sc.H_T_M;
    W_T_B_nom = W_T_M0 * Inverse(chain_nominal.ForwardKinematics(q_hat0) * H_T_M_nom);
    W_T_B_nom = PerturbPose(W_T_B_nom, sc.errors.registration_sigma_m,
                            sc.errors.registration_sigma_rad, &world_rng);
  }

  // Noise streams: distinct per run, fixed by the seed.
  const uint64_t run_id = (speed_mps == o.slow_speed_mps ? 0u : 2u) + (use_observer ? 1u : 0u);
  std::mt19937_64 noise_rng(o.seed * 1000003u + 17u * run_id + 1u);
  OtsModel ots(sc.ots, noise_rng());
  std::normal_distribution<double> n01(0.0, 1.0);

  SeaArm arm(truth, sc.q_start, dt, sc.physics_substeps);
  JointController joint_controller(
      nominal,
      JointControllerGains::Tuned(nominal, sc.joint_bandwidth_hz, sc.joint_damping_ratio,
                                  sc.joint_torque_gain, sc.joint_integral_hz),
      dt);
  TaskSpaceControllerOptions copt = o.controller;
  copt.use_observer = use_observer;
  copt.observer.ots_latency_s = sc.ots.latency_s;
  copt.observer.robot_rate_hz = sc.robot_rate_hz;
  TaskSpaceController controller(chain_nominal, W_T_B_nom, H_T_M_nom, sc.q_start, copt);
  controller.Reset(q_hat0);

  const Pose W_T_M_des0 = W_T_B_nom * chain_nominal.ForwardKinematics(q_hat0) * H_T_M_nom;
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
  const int log_every = std::max(1, static_cast<int>(std::lround(sc.robot_rate_hz / o.log_rate_hz)));
  run.samples.reserve(static_cast<size_t>(steps / log_every + 2));

  std::deque<PendingFrame> pending;
  std::vector<MarkerObservation> observations;
  double next_capture_s = 0.0;
  double steady_sum_m = 0.0, steady_sum_rad = 0.0;
  int64_t steady_count = 0;
  double last_unsettled_s = -1.0;
  JointVector tau_meas(truth.num_joints());

  for (int64_t k = 0; k <= steps; ++k) {
    const double t = k * dt;
    // Sensors of the robot (paper eq. 8).
    for (int i = 0; i < tau_meas.size(); ++i) {
      tau_meas[i] = arm.tau()[i] + sc.torque_sensor_noise_nm * n01(noise_rng);
    }
    const JointVector q_hat = arm.theta() - tau_meas.cwiseQuotient(K_nom);
    const Pose W_T_M_true = sc.W_T_B * chain_true.ForwardKinematics(arm.q()) * sc.H_T_M;

    // The OTS: capture at its rate, deliver after its latency.
    if (t + 1e-12 >= next_capture_s) {
      next_capture_s += 1.0 / sc.ots.rate_hz;
      const bool dropped = t >= o.dropout_start_s && t < o.dropout_start_s + o.dropout_duration_s;
      if (dropped) {
        ++s.ots_frames_lost;
      } else {
        ots.Observe(sc.robot_markers, W_T_M_true, &observations);
        const PointSetFitResult fit =
            FitPointSet(sc.robot_markers, observations.data(),
                        static_cast<int>(observations.size()), sc.ots.quality_min);
        if (fit.ok) {
          pending.push_back({t + sc.ots.latency_s, fit.W_T_body});
        } else {
          ++s.ots_frames_lost;
        }
      }
    }
    while (!pending.empty() && pending.front().t_rx_s <= t + 1e-12) {
      if (controller.AddMarkerFrame(pending.front().t_rx_s, pending.front().W_T_M) ==
          ObservationResult::kAccepted) {
        ++s.ots_frames_accepted;
      }
      pending.pop_front();
    }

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

    const TaskSpaceController::Command& cmd = controller.Step(t, dt, q_hat, W_T_M_des);
    if (k % log_every == 0) {
      TaskSpaceSample smp;
      smp.t_s = t;
      smp.W_p_des = W_T_M_des.translation();
      smp.W_p_true = W_T_M_true.translation();
      smp.W_e_p = e_p;
      smp.W_e_r = e_r;
      smp.B_xi_Bk.head<3>() = controller.B_T_Bk_in_use().translation();
      smp.B_xi_Bk.tail<3>() = LogSo3(controller.B_T_Bk_in_use().linear());
      smp.observer_holding = cmd.observer_holding;
      run.samples.push_back(smp);
    }
    if (!s.stable) break;
    arm.Step(joint_controller.Update(cmd.q_d, cmd.qd_d, arm.theta(), arm.theta_dot(), tau_meas));
  }
  s.steady_error_m = steady_count ? steady_sum_m / steady_count : std::nan("");
  s.steady_error_rad = steady_count ? steady_sum_rad / steady_count : std::nan("");
  if (!s.stable || last_unsettled_s >= t_stop - dt) {
    s.settle_time_s = std::numeric_limits<double>::quiet_NaN();
  } else {
    s.settle_time_s = last_unsettled_s < 0.0 ? 0.0 : last_unsettled_s + dt - s.motion_end_s;
  }
  s.final_correction_m = controller.B_T_Bk_in_use().translation().norm();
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
