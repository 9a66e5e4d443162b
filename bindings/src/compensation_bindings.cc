// mocomp.core, compensation: the target estimate the compensator follows, the motion
// compensator with its safety supervisor, desired-pose trajectories and the motion-adaptive
// velocity filter.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "mocomp/core/adaptive_velocity_filter.h"
#include "mocomp/core/check.h"
#include "mocomp/core/motion_compensation.h"
#include "mocomp/core/pose_trajectory.h"

namespace py = pybind11;

namespace mocomp::bindings {

void BindCompensation(py::module_& m) {
  py::class_<TargetEstimate>(m, "TargetEstimate",
                             "The latency-compensated target estimate the compensator follows.")
      .def(py::init<>())
      .def_readwrite("initialised", &TargetEstimate::initialised)
      .def_property(
          "W_T_O", [](const TargetEstimate& t) { return Eigen::Matrix4d(t.W_T_O.matrix()); },
          [](TargetEstimate& t, const Eigen::Matrix4d& M) { t.W_T_O = PoseFromMatrix(M); })
      .def_readwrite("W_v_O", &TargetEstimate::W_v_O, "m/s")
      .def_readwrite("W_w_O", &TargetEstimate::W_w_O, "rad/s, in W")
      .def_readwrite("time_since_frame_s", &TargetEstimate::time_since_frame_s)
      .def_readwrite("sigma_p_m", &TargetEstimate::sigma_p_m)
      .def_readwrite("age_s", &TargetEstimate::age_s)
      .def_readwrite("W_p_O_at_frame", &TargetEstimate::W_p_O_at_frame,
                     "O's origin at the newest fused frame's capture time (m, in W)")
      .def_readwrite("frame_age_s", &TargetEstimate::frame_age_s,
                     "how long before the estimate's time that frame was captured (s)")
      .def_readwrite("frame_period_s", &TargetEstimate::frame_period_s, "1 / the OTS rate (s)");
  m.def("TargetEstimateFromEkf", &TargetEstimateFromEkf, py::arg("ekf"),
        "The compensator's view of the EKF's newest state.");

  py::class_<MotionCompensatorOptions>(
      m, "MotionCompensatorOptions",
      "The compensator: mode ('paper': 10 Hz command low-pass; 'predictive': two poles and a "
      "prediction across their delay and the arm's), cutoffs (Hz), arm delay (s), and whether "
      "'predictive' predicts with the motion-adaptive velocity (AdaptiveVelocityFilter, times "
      "adaptive_velocity_gain) or the EKF's.")
      .def(py::init<>())
      .def_property(
          "mode", [](const MotionCompensatorOptions& o) { return CompensationModeName(o.mode); },
          [](MotionCompensatorOptions& o, const std::string& s) {
            o.mode = ParseCompensationMode(s);
          },
          "'paper' or 'predictive'")
      .def_readwrite("command_cutoff_hz", &MotionCompensatorOptions::command_cutoff_hz)
      .def_readwrite("predictive_cutoff_hz", &MotionCompensatorOptions::predictive_cutoff_hz)
      .def_readwrite("arm_delay_s", &MotionCompensatorOptions::arm_delay_s)
      .def_readwrite("adaptive_velocity", &MotionCompensatorOptions::adaptive_velocity)
      .def_readwrite("adaptive_velocity_gain", &MotionCompensatorOptions::adaptive_velocity_gain)
      .def_readwrite("velocity_noise_mps", &MotionCompensatorOptions::velocity_noise_mps,
                     "the prediction's velocity v is shrunk by |v|^2 / (|v|^2 + s^2) (m/s; 0: "
                     "off)")
      .def_readwrite("respiratory_prediction", &MotionCompensatorOptions::respiratory_prediction,
                     "'predictive': a respiratory model (RLS on the frames' positions) predicts "
                     "the translation, weighed online against the velocity's prediction")
      .def_readwrite("respiratory_order", &MotionCompensatorOptions::respiratory_order)
      .def_readwrite("respiratory_step_s", &MotionCompensatorOptions::respiratory_step_s);

  py::class_<MotionCompensator>(
      m, "MotionCompensator",
      "Paper V.B: target estimate -> commanded marker pose W_T_M through the virtual tool "
      "O_T_M_des, the command low-pass and the safety supervisor.")
      .def(py::init<const MotionCompensatorOptions&>(), py::arg("options"))
      .def(
          "Reset",
          [](MotionCompensator& c, const Eigen::Matrix4d& W_T_M) {
            c.Reset(PoseFromMatrix(W_T_M));
          },
          py::arg("W_T_M"), "Starts at rest with the robot's marker at W_T_M.")
      .def(
          "Step",
          [](MotionCompensator& c, double dt_s, const TargetEstimate& target,
             const Eigen::Matrix4d& O_T_M_des) {
            return Eigen::Matrix4d(c.Step(dt_s, target, PoseFromMatrix(O_T_M_des)).matrix());
          },
          py::arg("dt_s"), py::arg("target"), py::arg("O_T_M_des"),
          "One robot cycle; returns the commanded W_T_M (4 x 4).")
      .def_property_readonly("prediction_horizon_s", &MotionCompensator::prediction_horizon_s,
                             "How far ahead 'predictive' predicts the target (s); 0 for 'paper'. "
                             "Pass a desired relative trajectory this far ahead.")
      .def_property_readonly("holding",
                             [](const MotionCompensator& c) { return c.supervisor().holding(); })
      .def_property_readonly(
          "hold_reason",
          [](const MotionCompensator& c) { return HoldReasonName(c.supervisor().reason()); })
      .def_property_readonly("holds",
                             [](const MotionCompensator& c) { return c.supervisor().holds(); })
      .def_property_readonly("respiratory_weight", &MotionCompensator::respiratory_weight,
                             "the respiratory model's weight in the command's translation (0 "
                             "without it, before it has learnt, or where the velocity predicts "
                             "better)");

  py::class_<PoseTrajectory>(
      m, "PoseTrajectory",
      "A pose over time through waypoints (a desired relative pose O_T_M_des that moves), along "
      "the geodesic between them; the first pose before the first time, the last after the last.")
      .def(py::init([](const std::vector<double>& t_s, const std::vector<Eigen::Matrix4d>& poses) {
             std::vector<Pose> p;
             for (const Eigen::Matrix4d& T : poses) p.push_back(PoseFromMatrix(T));
             return PoseTrajectory(t_s, p);
           }),
           py::arg("t_s"), py::arg("poses"))
      .def(
          "At",
          [](const PoseTrajectory& tr, double t_s) { return Eigen::Matrix4d(tr.At(t_s).matrix()); },
          py::arg("t_s"), "The pose (4 x 4) at t_s.");

  py::class_<AdaptiveVelocityFilterOptions>(
      m, "AdaptiveVelocityFilterOptions",
      "The observer bank's bandwidths (Hz, increasing), the scoring horizon and period (s) and "
      "the time constants of the scores and of the blend (s).")
      .def(py::init<>())
      .def_readwrite("bandwidths_hz", &AdaptiveVelocityFilterOptions::bandwidths_hz)
      .def_readwrite("score_horizon_s", &AdaptiveVelocityFilterOptions::score_horizon_s)
      .def_readwrite("score_period_s", &AdaptiveVelocityFilterOptions::score_period_s)
      .def_readwrite("score_rise_time_constant_s",
                     &AdaptiveVelocityFilterOptions::score_rise_time_constant_s)
      .def_readwrite("score_fall_time_constant_s",
                     &AdaptiveVelocityFilterOptions::score_fall_time_constant_s)
      .def_readwrite("blend_time_constant_s",
                     &AdaptiveVelocityFilterOptions::blend_time_constant_s);

  py::class_<AdaptiveVelocityFilter>(
      m, "AdaptiveVelocityFilter",
      "The velocity of a moving point from its noisy position and velocity, with a bandwidth "
      "that follows the motion: third-order observers and the measured velocity, scored by "
      "their short predictions (what the predictive compensator predicts with).")
      .def(py::init<const AdaptiveVelocityFilterOptions&>(),
           py::arg("options") = AdaptiveVelocityFilterOptions())
      .def("Reset", &AdaptiveVelocityFilter::Reset, py::arg("W_p_m"), py::arg("W_v_mps"),
           "Restarts every observer at W_p_m (m) moving with W_v_mps and forgets the scores.")
      .def(
          "Step",
          [](AdaptiveVelocityFilter& f, double dt_s, const Eigen::Vector3d& W_p_m,
             const Eigen::Vector3d& W_v_mps) {
            return Eigen::Vector3d(f.Step(dt_s, W_p_m, W_v_mps));
          },
          py::arg("dt_s"), py::arg("W_p_m"), py::arg("W_v_mps"),
          "One step with the measured position (m) and velocity (m/s); returns the velocity.")
      .def_property_readonly(
          "weights", [](const AdaptiveVelocityFilter& f) { return f.weights(); },
          "Blend weights of the observers (slowest first) and, last, of the measured velocity.")
      .def_property_readonly(
          "scores", [](const AdaptiveVelocityFilter& f) { return f.scores(); },
          "Running mean squared prediction errors (m^2), per candidate.");
}

}  // namespace mocomp::bindings
