#include <algorithm>
#include <sstream>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "dict_fields.h"
#include "mocomp/core/check.h"
#include "mocomp/sim/calibration_experiment.h"
#include "mocomp/sim/config/scenario_config.h"
#include "mocomp/sim/motion_compensation_experiment.h"
#include "mocomp/sim/simulate_overrides.h"
#include "mocomp/sim/task_space_experiment.h"
#include "mocomp/sim/tracking_experiment.h"

namespace py = pybind11;

namespace mocomp::bindings {

void BindSim(py::module_& m) {
  m.def(
      "RunTaskSpaceMove",
      [](double speed_mps, bool use_observer, uint64_t seed, bool perfect_model) {
        sim::TaskSpaceExperimentOptions o;
        o.seed = seed;
        o.scenario.perfect_model = perfect_model;
        const sim::TaskSpaceRun run = sim::RunTaskSpaceMove(o, speed_mps, use_observer);
        const size_t n = run.samples.size();
        Eigen::VectorXd t(n);
        Eigen::MatrixXd e_p(n, 3), e_r(n, 3);
        for (size_t i = 0; i < n; ++i) {
          t[i] = run.samples[i].t_s;
          e_p.row(i) = run.samples[i].W_e_p.transpose();
          e_r.row(i) = run.samples[i].W_e_r.transpose();
        }
        py::dict d = ToDict(run.summary);
        d["t_s"] = t;
        d["error_m"] = e_p;
        d["error_rad"] = e_r;
        return d;
      },
      py::arg("speed_mps") = 0.1, py::arg("use_observer") = true, py::arg("seed") = 1,
      py::arg("perfect_model") = false,
      "One 100 mm move of the task-space experiment (paper V.A) on the default scenario.\n"
      "Returns a dict with the summary (mm, deg, s) and the time series t_s (N), error_m (N x 3,\n"
      "true minus desired marker position in W) and error_rad (N x 3, rotation vector).");

  // Its own IsValid and copies: the base's would check only the setup and copy only the setup.
  DefOptions(py::class_<sim::ImuModelOptions, ImuSetup>(
                 m, "ImuModelOptions",
                 "The simulated IMU (DESIGN.md section 7): a core.ImuSetup (rate, white noise "
                 "and bias random walks per sqrt(Hz)) and an initial bias drawn once. The EKF of "
                 "a simulated session models the setup as it is."))
      .def(py::init<>())
      .def_readwrite("initial_gyro_bias_sigma", &sim::ImuModelOptions::initial_gyro_bias_sigma,
                     "rad/s")
      .def_readwrite("initial_accel_bias_sigma", &sim::ImuModelOptions::initial_accel_bias_sigma,
                     "m/s^2");

  DefOptions(py::class_<sim::StereoOtsOptions, OtsStream>(
                 m, "StereoOtsOptions",
                 "The simulated stereo tracker: its frames' stream (core.OtsStream: rate, "
                 "latency, quality threshold), two pinhole cameras W_T_C (2 x 4 x 4), their "
                 "centroid noise (px, 1 sigma) and the markers' quality and reflections. The "
                 "estimators' noise figures follow from this geometry."))
      .def(py::init(&sim::StereoOtsOptions::Default), "The default rig: 1.4 m baseline.")
      .def_property(
          "W_T_C", [](const sim::StereoOtsOptions& o) { return PosesToArray(o.W_T_C); },
          [](sim::StereoOtsOptions& o, const py::array_t<double>& a) {
            o.W_T_C = PosesFromArray(a);
          },
          "camera poses in W (z forward, x right), N x 4 x 4")
      .def_readwrite("focal_px", &sim::StereoOtsOptions::focal_px)
      .def_readwrite("centroid_noise_px", &sim::StereoOtsOptions::centroid_noise_px)
      .def_readwrite("quality_low", &sim::StereoOtsOptions::quality_low,
                     "marker quality uniform in [quality_low, 1] ...")
      .def_readwrite("low_quality_probability", &sim::StereoOtsOptions::low_quality_probability,
                     "... except for these, at 0.3")
      .def_readwrite("reflection_probability", &sim::StereoOtsOptions::reflection_probability,
                     "per marker and frame")
      .def_readwrite("reflection_offset_m", &sim::StereoOtsOptions::reflection_offset_m);

  py::class_<sim::HandHeldMotionOptions>(
      m, "HandHeldMotionOptions",
      "A target moved by hand: on every translation and rotation axis a sum of sines_per_axis "
      "sines with random phases and frequencies in [min_frequency_hz, max_frequency_hz]; their "
      "sum peaks at the axis' amplitude and starts at W_T_O0 (each sine starts at zero).")
      .def(py::init<>())
      .def_property(
          "W_T_O0",
          [](const sim::HandHeldMotionOptions& o) { return Eigen::Matrix4d(o.W_T_O0.matrix()); },
          [](sim::HandHeldMotionOptions& o, const Eigen::Matrix4d& M) {
            o.W_T_O0 = PoseFromMatrix(M);
          },
          "where the motion starts (4 x 4)")
      .def_readwrite("translation_amplitude_m",
                     &sim::HandHeldMotionOptions::translation_amplitude_m, "peak per axis of W (m)")
      .def_readwrite("rotation_amplitude_rad", &sim::HandHeldMotionOptions::rotation_amplitude_rad,
                     "peak per axis of O (rad)")
      .def_readwrite("min_frequency_hz", &sim::HandHeldMotionOptions::min_frequency_hz)
      .def_readwrite("max_frequency_hz", &sim::HandHeldMotionOptions::max_frequency_hz)
      .def_readwrite("sines_per_axis", &sim::HandHeldMotionOptions::sines_per_axis);

  py::class_<sim::TrackingScenario>(
      m, "TrackingScenario",
      "A simulated target-tracking session (paper IV): hand-held or breathing motion of a "
      "4-marker platform with an IMU, a stereo OTS with latency, occlusion phases "
      "[(start_s, end_s, [visible markers])].")
      .def(py::init(&sim::TrackingScenario::Default), "The default 30 s hand-held session.")
      .def_static("Default", &sim::TrackingScenario::Default)
      .def_readwrite("duration_s", &sim::TrackingScenario::duration_s)
      .def_readwrite("breathing", &sim::TrackingScenario::breathing)
      .def_readwrite("ots", &sim::TrackingScenario::ots,
                     "the stereo OTS and its frames' rate and latency (StereoOtsOptions)")
      .def_readwrite("seed", &sim::TrackingScenario::seed)
      .def_readwrite("W_g", &sim::TrackingScenario::W_g)
      .def_readwrite("imu", &sim::TrackingScenario::imu, "the target's IMU (ImuModelOptions)")
      .def_readwrite("hand_held", &sim::TrackingScenario::hand_held,
                     "the target's motion unless breathing (HandHeldMotionOptions)")
      .def_property(
          "filter_acceleration_model",
          [](const sim::TrackingScenario& s) {
            return AccelerationModelName(s.filter_motion.acceleration_model);
          },
          [](sim::TrackingScenario& s, const std::string& name) {
            s.filter_motion.acceleration_model = AccelerationModelFromName(name);
          },
          "the EKF's use of the accelerometer (see OtsImuEkfOptions.acceleration_model)")
      .def_property(
          "filter_jerk_density",
          [](const sim::TrackingScenario& s) { return s.filter_motion.jerk_density; },
          [](sim::TrackingScenario& s, double v) { s.filter_motion.jerk_density = v; },
          "the EKF's white-jerk prior (m/s^3/sqrt(Hz))")
      .def_property(
          "filter_snap_density",
          [](const sim::TrackingScenario& s) { return s.filter_motion.snap_density; },
          [](sim::TrackingScenario& s, double v) { s.filter_motion.snap_density = v; },
          "the EKF's white-snap prior with the jerk as a state (m/s^4/sqrt(Hz))")
      .def_property(
          "phases",
          [](const sim::TrackingScenario& s) {
            py::list l;
            for (const auto& p : s.phases) l.append(py::make_tuple(p.start_s, p.end_s, p.visible));
            return l;
          },
          [](sim::TrackingScenario& s,
             const std::vector<std::tuple<double, double, std::vector<int>>>& l) {
            s.phases.clear();
            for (const auto& [a, b, v] : l) s.phases.push_back({a, b, v});
          });

  m.def(
      "SimulateTrackingSession",
      [](const sim::TrackingScenario& sc) {
        py::gil_scoped_release release;
        return sim::SimulateTrackingSession(sc);
      },
      py::arg("scenario"), "The session the scenario's sensors record, with the truth (IMU rate).");

  m.def(
      "CheckMotionCompensationScenario",
      [](const std::string& path) {
        return sim::LoadMotionCompensationScenario(path).scenario.description;
      },
      py::arg("path"),
      "Reads a scenario file (config/scenarios/*.yaml) and returns its description; raises "
      "ValueError naming the file, the line and the problem.");

  m.def(
      "RunMotionCompensation",
      [](const std::string& scenario_file, const std::string& mode, int64_t seed, double duration_s,
         bool command_per_imu_sample, double accel_noise_density, double ots_latency_s,
         const std::string& acceleration_model, double jerk_density, double snap_density,
         const std::string& motion_bank, double process_noise_time_constant_s) {
        sim::MotionCompensationOptions o;
        if (!scenario_file.empty()) o = sim::LoadMotionCompensationScenario(scenario_file, o);
        if (seed >= 0) o.scenario.seed = static_cast<uint64_t>(seed);
        if (duration_s > 0.0) o.scenario.duration_s = duration_s;
        o.command_per_imu_sample = command_per_imu_sample;
        sim::SimulateOverrides overrides;
        overrides.accel_noise_density = accel_noise_density;
        overrides.ots_latency_s = ots_latency_s;
        overrides.acceleration_model = acceleration_model;
        overrides.jerk_density = jerk_density;
        overrides.snap_density = snap_density;
        overrides.process_noise_time_constant_s = process_noise_time_constant_s;
        // One string, as a sweep's parameter value is: the names apart by spaces or commas.
        std::string names = motion_bank;
        std::replace(names.begin(), names.end(), ',', ' ');
        std::istringstream words(names);
        for (std::string name; words >> name;) overrides.motion_bank.push_back(name);
        overrides.ApplyTo(&o.scenario);
        const sim::MotionCompensationRun run =
            WithoutGil([&] { return sim::RunMotionCompensation(o, ParseCompensationMode(mode)); });
        const sim::MotionCompensationSummary& s = run.summary;
        py::dict d = ToDict(s);
        const size_t n = run.samples.size();
        Eigen::VectorXd t(n);
        Eigen::MatrixXd p(n, 3), r(n, 3), e_p(n, 3), e_r(n, 3), xi(n, 6);
        Eigen::VectorXi holding(n);
        for (size_t i = 0; i < n; ++i) {
          const sim::MotionCompensationSample& x = run.samples[i];
          t[i] = x.t_s;
          p.row(i) = x.W_p_motion.transpose();
          r.row(i) = x.W_r_motion.transpose();
          e_p.row(i) = x.W_e_p.transpose();
          e_r.row(i) = x.W_e_r.transpose();
          xi.row(i) = x.B_xi_Bk.transpose();
          holding[i] = x.holding;
        }
        d["t_s"] = t;
        d["motion_m"] = p;
        d["motion_rad"] = r;
        d["error_m"] = e_p;
        d["error_rad"] = e_r;
        d["correction"] = xi;
        d["holding"] = holding;
        return d;
      },
      py::arg("scenario_file") = "", py::arg("mode") = "predictive", py::arg("seed") = -1,
      py::arg("duration_s") = 0.0, py::arg("command_per_imu_sample") = false,
      py::arg("accel_noise_density") = 0.0, py::arg("ots_latency_s") = std::nan(""),
      py::arg("acceleration_model") = "", py::arg("jerk_density") = 0.0,
      py::arg("snap_density") = 0.0, py::arg("motion_bank") = "",
      py::arg("process_noise_time_constant_s") = std::nan(""),
      "One motion-compensation run (paper V.B) of a scenario file (config/scenarios/*.yaml; "
      "empty: the default hand-held scenario) in 'paper' or 'predictive' mode; "
      "command_per_imu_sample: one command per IMU sample, as from `mocomp serve --compensate`, "
      "the robot extrapolating between them (default: one per robot cycle). "
      "accel_noise_density (m/s^2/sqrt(Hz)), ots_latency_s, acceleration_model, jerk_density and "
      "snap_density override the scenario's as `mocomp simulate`'s options of those names do, "
      "motion_bank as --motion-bank does (the priors' names apart by spaces) and "
      "process_noise_time_constant_s as --process-noise-time-constant does (0: no adaptation) "
      "(0, NaN or '': the scenario's; NaN only for process_noise_time_constant_s). Returns the "
      "summary (mm, deg; estimate_error_mm and command_error_mm: the EKF's estimate and the "
      "target the command implies, against the truth) and time series t_s, motion_m / "
      "motion_rad (target displacement and rotation), error_m / error_rad (tool error), "
      "correction (the observer's, 6), holding.");

  m.def(
      "SimulateCalibration",
      [](int num_samples, int64_t seed, int bumped_samples, const std::vector<int>& moving_joints) {
        sim::CalibrationScenario sc;
        sc.num_samples = num_samples;
        if (seed >= 0) sc.seed = static_cast<uint64_t>(seed);
        sc.bumped_samples = bumped_samples;
        sc.moving_joints = moving_joints;
        const sim::CalibrationData data = WithoutGil([&] { return sim::SimulateCalibration(sc); });
        py::dict d;
        d["session"] = data.session;
        d["W_T_B"] = Eigen::Matrix4d(data.W_T_B.matrix());
        d["H_T_M"] = Eigen::Matrix4d(data.H_T_M.matrix());
        d["bumped"] = data.bumped;
        return d;
      },
      py::arg("num_samples") = 40, py::arg("seed") = -1, py::arg("bumped_samples") = 2,
      py::arg("moving_joints") = std::vector<int>{},
      "A simulated calibration session of the arm (a CalibrationSession) and its truth W_T_B, "
      "H_T_M, and the indices of the bumped samples.");
}

}  // namespace mocomp::bindings
