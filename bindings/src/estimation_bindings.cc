// mocomp.core, estimation: the EKF step by step and over a session, sessions in memory and the
// evaluation against truth (the compensator is in compensation_bindings.cc).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "dict_fields.h"
#include "mocomp/core/check.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/offline/occlusion_test.h"
#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/offline/tracking_replay.h"

namespace py = pybind11;

namespace mocomp::bindings {

namespace {

const char* FrameResultName(FrameResult r) {
  switch (r) {
    case FrameResult::kFused:
      return "fused";
    case FrameResult::kInitialised:
      return "initialised";
    case FrameResult::kReacquired:
      return "reacquired";
    case FrameResult::kNoUsableMarker:
      return "no_usable_marker";
    case FrameResult::kWaitingForInit:
      return "waiting_for_init";
    case FrameResult::kTooOld:
      return "too_old";
    case FrameResult::kOutOfOrder:
      return "out_of_order";
    case FrameResult::kPending:
      return "pending";
    case FrameResult::kNotFinite:
      return "not_finite";
  }
  return "unknown";
}

// One OTS frame from arrays: marker positions (K x 3, m, in W), their indices and qualities.
OtsFrame MakeFrame(double t_rx_s, const Eigen::MatrixXd& W_p, const std::vector<int>& marker,
                   const std::vector<double>& quality) {
  MOCOMP_THROW_UNLESS(W_p.cols() == 3 || W_p.size() == 0, "markers: a K x 3 array expected");
  MOCOMP_THROW_UNLESS(static_cast<size_t>(W_p.rows()) == marker.size(),
                      "markers and indices differ in length");
  MOCOMP_THROW_UNLESS(quality.empty() || quality.size() == marker.size(),
                      "quality must be empty or one value per marker");
  MOCOMP_THROW_UNLESS(marker.size() <= static_cast<size_t>(OtsFrame::kMaxMarkers),
                      "at most " << OtsFrame::kMaxMarkers << " markers per frame");
  OtsFrame f;
  f.t_rx_s = t_rx_s;
  for (size_t k = 0; k < marker.size(); ++k) {
    f.Add({marker[k], W_p.row(k).transpose(), quality.empty() ? 1.0 : quality[k]});
  }
  return f;
}

// ots.csv's rows of one body: t_rx_s, marker, x, y, z, quality.
Eigen::MatrixXd FramesToRows(const std::vector<OtsFrame>& frames) {
  size_t n = 0;
  for (const OtsFrame& f : frames) n += static_cast<size_t>(f.num_markers);
  Eigen::MatrixXd a(n, 6);
  size_t i = 0;
  for (const OtsFrame& f : frames) {
    for (int k = 0; k < f.num_markers; ++k, ++i) {
      const MarkerObservation& o = f.markers[k];
      a.row(i) << f.t_rx_s, o.marker, o.W_p.x(), o.W_p.y(), o.W_p.z(), o.quality;
    }
  }
  return a;
}

std::vector<OtsFrame> RowsToFrames(const Eigen::MatrixXd& a) {
  MOCOMP_THROW_UNLESS(a.cols() == 6 || a.size() == 0,
                      "ots: an M x 6 array [t_rx_s, marker, x, y, z, quality] expected");
  std::vector<OtsFrame> frames;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    if (frames.empty() || a(i, 0) != frames.back().t_rx_s) {
      frames.emplace_back();
      frames.back().t_rx_s = a(i, 0);
    }
    MOCOMP_THROW_UNLESS(
        frames.back().Add({static_cast<int>(a(i, 1)), a.row(i).segment<3>(2).transpose(), a(i, 5)}),
        "ots row " << i << ": more than " << OtsFrame::kMaxMarkers << " markers in one frame");
  }
  return frames;
}

}  // namespace

void BindTrackingTypes(py::module_& m) {
  DefOptions(py::class_<OtsImuEkfOptions>(
                 m, "OtsImuEkfOptions",
                 "Setup of the OTS/IMU EKF (config.yaml of a session): IMU noise, OTS "
                 "latency and noise, gate, marker geometry in O, O_T_U, W_g."))
      .def(py::init<>())
      .def_readwrite("imu", &OtsImuEkfOptions::imu,
                     "the IMU: rate, noise densities, bias walks (core.ImuSetup)")
      .def_property(
          "acceleration_model",
          [](const OtsImuEkfOptions& o) { return AccelerationModelName(o.acceleration_model); },
          [](OtsImuEkfOptions& o, const std::string& name) {
            o.acceleration_model = AccelerationModelFromName(name);
          },
          "'imu-input' (the paper: the accelerometer drives the prediction), "
          "'acceleration-state' (the accelerometer measures an acceleration state with a "
          "white-jerk prior) or 'jerk-state' (the same with a jerk state and a white-snap "
          "prior)")
      .def_readwrite("jerk_density", &OtsImuEkfOptions::jerk_density,
                     "the acceleration state's white-jerk prior (m/s^3/sqrt(Hz))")
      .def_readwrite("snap_density", &OtsImuEkfOptions::snap_density,
                     "the jerk state's white-snap prior (m/s^4/sqrt(Hz))")
      .def_property(
          "motion_bank",
          [](const OtsImuEkfOptions& o) {
            std::vector<std::string> names;
            for (const MotionPrior& prior : o.motion_bank) names.push_back(MotionPriorName(prior));
            return names;
          },
          [](OtsImuEkfOptions& o, const std::vector<std::string>& names) {
            std::string bad;
            if (!ParseMotionBank(names, &o.motion_bank, &bad)) {
              throw std::invalid_argument("motion_bank: " + std::string(kMotionPriorNames) +
                                          " expected, not '" + bad + "'");
            }
          },
          "a bank of motion priors run side by side and weighed online instead of the one "
          "model ([] : the one model), e.g. ['imu-input', 'acceleration-state:30']")
      .def_readwrite("bank_switch_probability", &OtsImuEkfOptions::bank_switch_probability,
                     "the probability per frame that the motion changes to another prior")
      .def_readwrite("bank_coast_after_s", &OtsImuEkfOptions::bank_coast_after_s,
                     "a bank's output is its first prior alone once no frame has been fused "
                     "for this long (s; 0: the mixture throughout)")
      .def_property(
          "process_noise_time_constant_s",
          [](const OtsImuEkfOptions& o) { return o.process_noise.time_constant_s; },
          [](OtsImuEkfOptions& o, double v) { o.process_noise.time_constant_s = v; },
          "how fast the process noise's scale follows the frames' NIS (s; 0: no adaptation)")
      .def_property(
          "process_noise_max_scale",
          [](const OtsImuEkfOptions& o) { return o.process_noise.max_scale; },
          [](OtsImuEkfOptions& o, double v) { o.process_noise.max_scale = v; },
          "the largest factor on the process noise's covariance")
      .def_property(
          "process_noise_nis_deadband",
          [](const OtsImuEkfOptions& o) { return o.process_noise.nis_deadband; },
          [](OtsImuEkfOptions& o, double v) { o.process_noise.nis_deadband = v; },
          "the NIS per degree of freedom above 1 that leaves the process noise's scale as it is")
      .def_readwrite("ots", &OtsImuEkfOptions::ots,
                     "the OTS: rate, latency, noise, quality threshold, cameras (core.OtsSetup)")
      .def_readwrite("gate_chi2", &OtsImuEkfOptions::gate_chi2)
      .def_readwrite("buffer_s", &OtsImuEkfOptions::buffer_s)
      .def_readwrite("reacquire_after_frames", &OtsImuEkfOptions::reacquire_after_frames,
                     "frames in a row with all of their 3+ markers gated after which the filter "
                     "starts again from the frame (0: never)")
      .def_readwrite("max_covariance_inflation", &OtsImuEkfOptions::max_covariance_inflation,
                     "largest factor by which the motion states' covariance is inflated so that "
                     "a frame most of whose markers lie outside the gate can be fused (1: never)")
      .def_readwrite("W_g", &OtsImuEkfOptions::W_g, "gravity in the OTS world W (m/s^2)")
      .def_property(
          "target_markers",
          [](const OtsImuEkfOptions& o) { return VectorsToArray(o.target.markers); },
          [](OtsImuEkfOptions& o, const Eigen::MatrixXd& a) {
            o.target.markers = RowsToVectors(a, "target_markers");
          },
          "marker geometry of the target in O (N x 3, m)")
      .def_property(
          "O_T_U", [](const OtsImuEkfOptions& o) { return Eigen::Matrix4d(o.O_T_U.matrix()); },
          [](OtsImuEkfOptions& o, const Eigen::Matrix4d& M) { o.O_T_U = PoseFromMatrix(M); },
          "pose of the IMU frame U on the target O (4 x 4)")
      .def_readwrite("init_sigma_p_m", &OtsImuEkfOptions::init_sigma_p_m)
      .def_readwrite("init_sigma_theta_rad", &OtsImuEkfOptions::init_sigma_theta_rad)
      .def_readwrite("init_sigma_v_mps", &OtsImuEkfOptions::init_sigma_v_mps)
      .def_readwrite("init_sigma_ba_mps2", &OtsImuEkfOptions::init_sigma_ba_mps2)
      .def_readwrite("init_sigma_bw_radps", &OtsImuEkfOptions::init_sigma_bw_radps)
      .def_readwrite("init_sigma_a_mps2", &OtsImuEkfOptions::init_sigma_a_mps2)
      .def_readwrite("init_sigma_j_mps3", &OtsImuEkfOptions::init_sigma_j_mps3);

  py::class_<EkfState>(m, "EkfState",
                       "State of paper eq. (13): pose and velocity of U in W, IMU biases in U, "
                       "and the acceleration of U in W.")
      .def(py::init<>())
      .def_readwrite("W_p_U", &EkfState::W_p_U, "m")
      .def_property(
          "W_R_U", [](const EkfState& x) { return Eigen::Matrix3d(x.W_q_U.toRotationMatrix()); },
          [](EkfState& x, const Eigen::Matrix3d& R) {
            x.W_q_U = Eigen::Quaterniond(R).normalized();
          },
          "rotation of U in W (3 x 3)")
      .def_readwrite("W_v_U", &EkfState::W_v_U, "m/s")
      .def_readwrite("U_b_a", &EkfState::U_b_a, "accelerometer bias (m/s^2)")
      .def_readwrite("U_b_w", &EkfState::U_b_w, "gyro bias (rad/s)")
      .def_readwrite("W_a_U", &EkfState::W_a_U, "acceleration without gravity (m/s^2)")
      .def_readwrite("W_j_U", &EkfState::W_j_U, "jerk (m/s^3)")
      .def_property_readonly(
          "W_T_U", [](const EkfState& x) { return Eigen::Matrix4d(ImuPose(x).matrix()); },
          "4 x 4 pose of U in W");

  DefCopy(
      py::class_<TrackingSession>(
          m, "TrackingSession",
          "A target-tracking session in memory (what a session folder holds). imu: N x 7 "
          "[t_s, wx, wy, wz (rad/s), ax, ay, az (m/s^2)] in U; ots: M x 6 rows [t_rx_s, marker, x, "
          "y, z (m, in W), quality], consecutive rows with the same receive time form a frame; "
          "truth_t_s (K) and truth_W_T_O (K x 4 x 4) from a simulator, empty for real data."))
      .def(py::init<>())
      .def_readwrite("filter", &TrackingSession::filter,
                     "the filter setup; a reference into the session (copy.copy it to vary it)")
      .def_property(
          "imu",
          [](const TrackingSession& s) {
            Eigen::MatrixXd a(s.imu.size(), 7);
            for (size_t i = 0; i < s.imu.size(); ++i) {
              a.row(i) << s.imu[i].t_s, s.imu[i].U_w.transpose(), s.imu[i].U_a.transpose();
            }
            return a;
          },
          [](TrackingSession& s, const Eigen::MatrixXd& a) {
            MOCOMP_THROW_UNLESS(a.cols() == 7 || a.size() == 0, "imu: an N x 7 array expected");
            s.imu.resize(a.rows());
            for (Eigen::Index i = 0; i < a.rows(); ++i) {
              s.imu[i].t_s = a(i, 0);
              s.imu[i].U_w = a.row(i).segment<3>(1).transpose();
              s.imu[i].U_a = a.row(i).segment<3>(4).transpose();
            }
          })
      .def_property(
          "ots", [](const TrackingSession& s) { return FramesToRows(s.ots); },
          [](TrackingSession& s, const Eigen::MatrixXd& a) { s.ots = RowsToFrames(a); })
      .def_property_readonly("num_frames", [](const TrackingSession& s) { return s.ots.size(); })
      .def_property(
          "truth_t_s",
          [](const TrackingSession& s) {
            Eigen::VectorXd t(s.truth_W_T_O.size());
            for (size_t i = 0; i < s.truth_W_T_O.size(); ++i) t[i] = s.truth_W_T_O[i].t_s;
            return t;
          },
          [](TrackingSession& s, const Eigen::VectorXd& t) {
            s.truth_W_T_O.resize(t.size());
            for (Eigen::Index i = 0; i < t.size(); ++i) s.truth_W_T_O[i].t_s = t[i];
          })
      .def_property(
          "truth_W_T_O",
          [](const TrackingSession& s) {
            std::vector<Pose> T;
            for (const StampedPose& p : s.truth_W_T_O) T.push_back(p.T);
            return PosesToArray(T);
          },
          [](TrackingSession& s, const py::array_t<double>& a) {
            const std::vector<Pose> T = PosesFromArray(a);
            MOCOMP_THROW_UNLESS(T.size() == s.truth_W_T_O.size(),
                                "set truth_t_s first; truth_W_T_O needs one pose per time");
            for (size_t i = 0; i < T.size(); ++i) s.truth_W_T_O[i].T = T[i];
          });

  py::class_<TrackingEstimate>(
      m, "TrackingEstimate",
      "An estimate at every output time: t_s (N), W_T_O (N x 4 x 4), W_v_U, U_b_a, U_b_w "
      "(N x 3), P_pose (N x 6 x 6, covariance of [dp, dtheta] of U), nis (K x 3: t_s, nis, dof), "
      "counters (dict).")
      .def(py::init<>())
      .def_property_readonly("mode",
                             [](const TrackingEstimate& e) { return TrackingModeName(e.mode); })
      .def_property_readonly("t_s", [](const TrackingEstimate& e) { return ToVector(e.t_s); })
      .def_property_readonly("W_T_O",
                             [](const TrackingEstimate& e) { return PosesToArray(e.W_T_O); })
      .def_property_readonly("W_v_U",
                             [](const TrackingEstimate& e) { return VectorsToArray(e.W_v_U); })
      .def_property_readonly("U_b_a",
                             [](const TrackingEstimate& e) { return VectorsToArray(e.U_b_a); })
      .def_property_readonly("U_b_w",
                             [](const TrackingEstimate& e) { return VectorsToArray(e.U_b_w); })
      .def_property_readonly("P_pose",
                             [](const TrackingEstimate& e) { return Matrices6ToArray(e.P_pose); })
      .def_property_readonly("nis",
                             [](const TrackingEstimate& e) {
                               Eigen::MatrixXd a(e.nis.size(), 3);
                               for (size_t i = 0; i < e.nis.size(); ++i) {
                                 a.row(i) << e.nis[i].t_s, e.nis[i].nis, e.nis[i].dof;
                               }
                               return a;
                             })
      .def_property_readonly("counters",
                             [](const TrackingEstimate& e) { return ToDict(e.counters); })
      .def("__len__", [](const TrackingEstimate& e) { return e.t_s.size(); });
}

void BindEstimation(py::module_& m) {
  BindTrackingTypes(m);

  py::class_<OtsImuEkf>(m, "OtsImuEkf",
                        "The tightly coupled OTS/IMU error-state EKF of paper IV, step by step. "
                        "Bad input is counted (counters), never raised.")
      .def(py::init<const OtsImuEkfOptions&>(), py::arg("options"))
      .def(
          "AddImu",
          [](OtsImuEkf& f, double t_s, const Eigen::Vector3d& U_w, const Eigen::Vector3d& U_a) {
            return f.AddImu({t_s, U_w, U_a});
          },
          py::arg("t_s"), py::arg("U_w"), py::arg("U_a"),
          "Predicts to the sample (angular rate rad/s, specific force m/s^2, in U). False when "
          "rejected (NaN, time not increasing).")
      .def(
          "AddOtsFrame",
          [](OtsImuEkf& f, double t_rx_s, const Eigen::MatrixXd& W_p,
             const std::vector<int>& marker, const std::vector<double>& quality) {
            return FrameResultName(f.AddOtsFrame(MakeFrame(t_rx_s, W_p, marker, quality)));
          },
          py::arg("t_rx_s"), py::arg("W_p"), py::arg("marker"),
          py::arg("quality") = std::vector<double>{},
          "Fuses a frame received at t_rx_s: marker positions W_p (K x 3, m, in W), their indices "
          "in the target's geometry, optional qualities. Returns what became of it: 'fused', "
          "'initialised', 'no_usable_marker', 'waiting_for_init', 'too_old', 'out_of_order', "
          "'pending' or 'not_finite'.")
      .def_property_readonly("initialised", &OtsImuEkf::initialised)
      .def_property_readonly("time_s", &OtsImuEkf::time_s)
      .def_property_readonly("state", &OtsImuEkf::state)
      .def_property_readonly(
          "covariance", [](const OtsImuEkf& f) { return Eigen::MatrixXd(f.covariance()); },
          "21 x 21, error state [dp, dtheta, dv, db_a, db_w, da, dj]; the rows of the states a "
          "model does not estimate (da and dj with the paper's model, dj with the acceleration "
          "state) are zero")
      .def_property_readonly(
          "W_T_O", [](const OtsImuEkf& f) { return Eigen::Matrix4d(f.W_T_O().matrix()); },
          "latency-compensated target pose at time_s (4 x 4)")
      .def_property_readonly("last_nis", &OtsImuEkf::last_nis)
      .def_property_readonly("last_nis_dof", &OtsImuEkf::last_nis_dof)
      .def_property_readonly("bank_weights", &OtsImuEkf::bank_weights,
                             "the weight of each prior of motion_bank after the last frame "
                             "([] without a bank)")
      .def_property_readonly("process_noise_scale", &OtsImuEkf::process_noise_scale,
                             "the factor on the process noise's covariance (1 with "
                             "process_noise_time_constant_s 0)")
      .def_property_readonly("marker_noise_scale_lateral", &OtsImuEkf::marker_noise_scale_lateral,
                             "the factor on the markers' noise variance across the line of "
                             "sight, from the residuals of each frame's own rigid fit (1 with "
                             "process_noise_time_constant_s 0)")
      .def_property_readonly("marker_noise_scale_along", &OtsImuEkf::marker_noise_scale_along,
                             "the same along the line of sight (without camera centres the "
                             "two are one factor on the whole)")
      .def_property_readonly("counters", [](const OtsImuEkf& f) { return ToDict(f.counters()); });

  m.def(
      "ReplayTracking",
      [](const TrackingSession& s, const std::string& mode) {
        py::gil_scoped_release release;
        return ReplayTracking(s, ParseTrackingMode(mode));
      },
      py::arg("session"), py::arg("mode") = "tight",
      "Runs a whole session through 'tight' (the paper's EKF), 'loose' or 'ots-only' in one "
      "call; returns a TrackingEstimate.");

  m.def(
      "EvaluateTracking",
      [](const TrackingSession& s, const TrackingEstimate& e, double startup_s) {
        TrackingEvaluationOptions o;
        o.startup_s = startup_s;
        return ToDict(EvaluateTracking(s, e, o));
      },
      py::arg("session"), py::arg("estimate"), py::arg("startup_s") = 2.0,
      "Errors of an estimate against the session's truth (mm, deg) by phase, lag_ms, NEES/NIS "
      "consistency; rms_along_mm / rms_across_mm: the position error along the line of sight "
      "from the cameras' centre and across it (per axis), NaN without camera centres. "
      "ValueError without truth.");

  m.def(
      "ScoreByHiddenMarkers",
      [](const TrackingSession& s, const std::string& mode, int hide_every, int drop_every) {
        HiddenMarkerOptions o;
        o.hide_every = hide_every;
        o.drop_every = drop_every;
        const HiddenMarkerScore score =
            WithoutGil([&] { return ScoreByHiddenMarkers(s, ParseTrackingMode(mode), o); });
        return ToDict(score);
      },
      py::arg("session"), py::arg("mode") = "tight", py::arg("hide_every") = 5,
      py::arg("drop_every") = 20,
      "Scores an estimator without truth (real recordings; `mocomp evaluate --hidden-markers`): "
      "one marker of every hide_every-th frame and every drop_every-th frame whole (0: none) "
      "are hidden from it and predicted from its estimate (the defaults are the command's). "
      "Returns {hidden_rms_mm, "
      "hidden_max_mm, hidden_n, dropped_rms_mm, dropped_max_mm, dropped_n}; ValueError when "
      "nothing could be scored.");

  m.def(
      "ScoreByOcclusionWindows",
      [](const TrackingSession& s, const std::string& mode, const std::string& kind,
         double window_s, double period_s) {
        OcclusionTestOptions o;
        MOCOMP_THROW_UNLESS(kind == "blackout" || kind == "single-marker",
                            "kind: blackout or single-marker expected, not '" << kind << "'");
        o.kind = kind == "blackout" ? OcclusionTestOptions::Kind::kBlackout
                                    : OcclusionTestOptions::Kind::kSingleMarker;
        o.window_s = window_s;
        o.period_s = period_s;
        const OcclusionTestScore score =
            WithoutGil([&] { return ScoreByOcclusionWindows(s, ParseTrackingMode(mode), o); });
        return ToDict(score);
      },
      py::arg("session"), py::arg("mode") = "tight", py::arg("kind") = "blackout",
      py::arg("window_s") = 0.2, py::arg("period_s") = 5.0,
      "The occlusion test of a recording (`mocomp evaluate --blackout S / --single-marker S`): "
      "every marker ('blackout') or all but one ('single-marker') hidden for window_s, a window "
      "every period_s at every phase. Returns {n, rms_mm, max_mm, hold_rms_mm, hold_max_mm, "
      "windows: [{start_s, end_s, n, rms_mm, max_mm, hold_rms_mm, hold_max_mm}]}, hold_*: holding "
      "the last pose the OTS saw.");

  m.def("ChiSquareQuantile", &ChiSquareQuantile, py::arg("p"), py::arg("dof"),
        "p-quantile of the chi-square distribution (Wilson-Hilferty).");
}

}  // namespace mocomp::bindings
