// mocomp.calib: robot-world/hand-eye calibration (marker points and pose pairs), the windowed
// smoother and its cross-check of the EKF.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "dict_fields.h"
#include "mocomp/calib/cross_validation.h"
#include "mocomp/calib/pose_pair_calibration.h"
#include "mocomp/calib/pose_suggestion.h"
#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/calib/target_calibration.h"
#include "mocomp/calib/time_offset_calibration.h"
#include "mocomp/calib/tracking_cross_check.h"
#include "mocomp/calib/windowed_smoother.h"
#include "mocomp/core/calibration_sample.h"
#include "mocomp/core/check.h"

namespace py = pybind11;

namespace mocomp::bindings {
namespace {

constexpr double kDeg = 180.0 / M_PI;

calib::PosePairProblem PosePairsFromArrays(const py::array_t<double>& A,
                                           const py::array_t<double>& B, double sigma_m,
                                           double sigma_rad) {
  calib::PosePairProblem p;
  p.A = PosesFromArray(A);
  p.B = PosesFromArray(B);
  p.sigma_m = sigma_m;
  p.sigma_rad = sigma_rad;
  return p;
}

py::dict SmootherSummaryDict(const calib::WindowedSmootherSummary& s) {
  py::dict d;
  d["states"] = s.states;
  d["frames_skipped"] = s.frames_skipped;
  d["imu_rejected"] = s.imu_rejected;
  d["markers_used"] = s.markers_used;
  d["markers_gated"] = s.markers_gated;
  d["marginalized"] = s.marginalized;
  d["solves"] = s.solves;
  d["iterations"] = s.iterations;
  d["failed_solves"] = s.failed_solves;
  d["solve_time_s"] = s.solve_time_s;
  d["max_solve_time_s"] = s.max_solve_time_s;
  d["final_cost"] = s.final_cost;
  d["report"] = s.BriefReport();
  return d;
}

}  // namespace

void BindCalib(py::module_& m) {
  py::class_<CalibrationSession>(
      m, "CalibrationSession",
      "A calibration session: the arm's DH chain, the robot body's markers in M (N x 3, m), the "
      "samples (q: S x n link-side rad; markers: rows [sample, marker, x, y, z, quality] in W) "
      "and the tracker's noise.")
      .def(py::init<>())
      .def_readwrite("chain", &CalibrationSession::chain)
      .def_property(
          "robot_markers",
          [](const CalibrationSession& s) { return VectorsToArray(s.robot_markers.markers); },
          [](CalibrationSession& s, const Eigen::MatrixXd& a) {
            MOCOMP_THROW_UNLESS(a.cols() == 3, "robot_markers: an N x 3 array expected");
            s.robot_markers.markers.clear();
            for (Eigen::Index i = 0; i < a.rows(); ++i)
              s.robot_markers.markers.push_back(a.row(i).transpose());
          })
      .def_property(
          "q",
          [](const CalibrationSession& s) {
            const Eigen::Index n = s.samples.empty() ? 0 : s.samples[0].q.size();
            Eigen::MatrixXd a(s.samples.size(), n);
            for (size_t i = 0; i < s.samples.size(); ++i) a.row(i) = s.samples[i].q.transpose();
            return a;
          },
          [](CalibrationSession& s, const Eigen::MatrixXd& a) {
            MOCOMP_THROW_UNLESS(a.cols() <= JointVector::MaxRowsAtCompileTime,
                                "q: at most " << JointVector::MaxRowsAtCompileTime << " joints");
            s.samples.resize(a.rows());
            for (Eigen::Index i = 0; i < a.rows(); ++i) s.samples[i].q = a.row(i).transpose();
          })
      .def_property(
          "markers",
          [](const CalibrationSession& s) {
            size_t n = 0;
            for (const auto& x : s.samples) n += x.markers.size();
            Eigen::MatrixXd a(n, 6);
            size_t r = 0;
            for (size_t i = 0; i < s.samples.size(); ++i) {
              for (const MarkerObservation& o : s.samples[i].markers) {
                a.row(r++) << static_cast<double>(i), o.marker, o.W_p.transpose(), o.quality;
              }
            }
            return a;
          },
          [](CalibrationSession& s, const Eigen::MatrixXd& a) {
            MOCOMP_THROW_UNLESS(a.cols() == 6, "markers: an M x 6 array expected");
            for (auto& x : s.samples) x.markers.clear();
            for (Eigen::Index r = 0; r < a.rows(); ++r) {
              const auto i = static_cast<size_t>(a(r, 0));
              MOCOMP_THROW_UNLESS(
                  a(r, 0) >= 0 && i < s.samples.size(),
                  "markers row " << r << ": sample " << a(r, 0) << " does not exist (set q first)");
              s.samples[i].markers.push_back(
                  {static_cast<int>(a(r, 1)), a.row(r).segment<3>(2).transpose(), a(r, 5)});
            }
          })
      .def_readwrite("ots", &CalibrationSession::ots,
                     "the tracker: per-marker noise and the quality threshold (core.OtsSetup)")
      .def_property_readonly("num_samples",
                             [](const CalibrationSession& s) { return s.samples.size(); });

  m.def(
      "SolveRobotWorldHandEye",
      [](const CalibrationSession& session, bool opencv_start, double huber_sigmas,
         double outlier_sigmas, bool estimate_kinematics) {
        calib::RobotWorldHandEyeOptions o;
        o.opencv_start = opencv_start;
        o.huber_sigmas = huber_sigmas;
        o.outlier_sigmas = outlier_sigmas;
        o.estimate_kinematics = estimate_kinematics;
        const calib::RobotWorldHandEyeSummary s =
            WithoutGil([&] { return calib::SolveRobotWorldHandEye(session, o); });
        py::dict d = ToDict(s);
        d["chain"] = s.chain;
        return d;
      },
      py::arg("session"), py::arg("opencv_start") = true, py::arg("huber_sigmas") = 3.0,
      py::arg("outlier_sigmas") = 5.0, py::arg("estimate_kinematics") = false,
      "W_T_B and H_T_M from the marker points (one Ceres problem, robust, weighted by the "
      "tracker's noise). Returns the keys of calibration.yaml as a dict: poses (4 x 4), sigmas "
      "{translation_mm, rotation_deg}, the 12 x 12 correlation, residuals (mm), samples and "
      "outlier_samples, warnings; with estimate_kinematics the corrections per joint "
      "(kinematic_corrections: da_mm, dalpha_deg, dd_mm, dtheta_deg and their sigma) and those "
      "held fixed; and the corrected chain. ValueError on bad input.");

  m.def(
      "SolveAxZbWithTimeOffset",
      [](const Eigen::VectorXd& t_A, const py::array_t<double>& A, const Eigen::VectorXd& t_B,
         const py::array_t<double>& B, int bootstrap) {
        const std::vector<Pose> PA = PosesFromArray(A), PB = PosesFromArray(B);
        MOCOMP_THROW_UNLESS(static_cast<size_t>(t_A.size()) == PA.size() &&
                                static_cast<size_t>(t_B.size()) == PB.size(),
                            "time stamps and poses differ in length");
        std::vector<StampedPose> sa, sb;
        for (size_t i = 0; i < PA.size(); ++i)
          sa.push_back({t_A[static_cast<Eigen::Index>(i)], PA[i]});
        for (size_t i = 0; i < PB.size(); ++i)
          sb.push_back({t_B[static_cast<Eigen::Index>(i)], PB[i]});
        calib::TimeOffsetOptions o;
        o.bootstrap_replicates = bootstrap;
        const calib::TimeOffsetSummary r =
            WithoutGil([&] { return calib::SolveAxZbWithTimeOffset(sa, sb, o); });
        return ToDict(r);
      },
      py::arg("t_A"), py::arg("A"), py::arg("t_B"), py::arg("B"), py::arg("bootstrap") = 0,
      "A_i X = Z B(t_i + offset) for two unsynchronised pose streams (times in s, poses N x 4 x "
      "4): SolveAxZb's keys and the offset's, as the YAML of `mocomp calibrate`: time_offset_s "
      "with its sigmas (the cost's curvature, 10 time windows and, with bootstrap=N replicates, "
      "a block bootstrap over those windows).");

  m.def(
      "CalibrateTarget",
      [](const TrackingSession& session, bool estimate_geometry, bool estimate_latency,
         int bootstrap) {
        calib::TargetCalibrationOptions o;
        o.estimate_geometry = estimate_geometry;
        o.estimate_latency = estimate_latency;
        o.bootstrap_replicates = bootstrap;
        const calib::TargetCalibrationSummary r =
            WithoutGil([&] { return calib::CalibrateTarget(session, o); });
        return ToDict(r);
      },
      py::arg("session"), py::arg("estimate_geometry") = false, py::arg("estimate_latency") = true,
      py::arg("bootstrap") = calib::TargetCalibrationOptions{}.bootstrap_replicates,
      "The target platform from a hand-moved session: O_T_U (or the marker geometry, O from "
      "markers 0, 1, 2; bodies.target.markers), gravity W_g and the OTS latency, each with its "
      "1-sigma, as the YAML of `mocomp calibrate --target-session`. The sigmas come from a "
      "parametric bootstrap of `bootstrap` replicates (sigma_method 'bootstrap'; three solves "
      "each), or with bootstrap=0 from the covariance, which is too small for this problem "
      "(covariance_sigma_* are kept beside them). ValueError for bootstrap 1 or below 0.");

  m.def(
      "ClosedFormRobotWorldHandEye",
      [](const CalibrationSession& session, const std::string& method) -> py::object {
        Pose W_T_B, H_T_M;
        if (!calib::ClosedFormRobotWorldHandEye(session, method, &W_T_B, &H_T_M)) return py::none();
        return py::make_tuple(Eigen::Matrix4d(W_T_B.matrix()), Eigen::Matrix4d(H_T_M.matrix()));
      },
      py::arg("session"), py::arg("method") = "shah",
      "OpenCV's calibrateRobotWorldHandEye ('shah' or 'li') on the fitted marker-body poses: "
      "(W_T_B, H_T_M), or None when it fails.");

  m.def(
      "MarkerPredictionRms",
      [](const CalibrationSession& session, const Eigen::Matrix4d& W_T_B,
         const Eigen::Matrix4d& H_T_M) {
        return calib::MarkerPredictionRms(session, PoseFromMatrix(W_T_B), PoseFromMatrix(H_T_M));
      },
      py::arg("session"), py::arg("W_T_B"), py::arg("H_T_M"),
      "RMS marker prediction error (m) of a registration on the session's samples.");

  m.def(
      "SolveAxZb",
      [](const py::array_t<double>& A, const py::array_t<double>& B, double sigma_m,
         double sigma_rad) {
        const calib::PosePairSummary s =
            calib::SolveAxZb(PosePairsFromArrays(A, B, sigma_m, sigma_rad));
        return ToDict(s);
      },
      py::arg("A"), py::arg("B"), py::arg("sigma_m") = 1e-3, py::arg("sigma_rad") = 1e-3,
      "Pose-pair calibration A_i X = Z B_i (A, B: N x 4 x 4). Returns the keys of the YAML of "
      "`mocomp calibrate --a-poses` as a dict: X, Z, their sigmas, residuals (mm, deg), "
      "outlier_pairs, warnings, condition_number (of the correlations of X and Z), X_translation "
      "/ Z_translation (the least determined direction and its sigma, mm), the rotation spreads.");

  m.def(
      "CrossValidateAxZb",
      [](const py::array_t<double>& A, const py::array_t<double>& B, int folds, double sigma_m,
         double sigma_rad) {
        const calib::HeldOutError e =
            calib::CrossValidateAxZb(PosePairsFromArrays(A, B, sigma_m, sigma_rad), folds);
        return ToDict(e);
      },
      py::arg("A"), py::arg("B"), py::arg("folds") = 5, py::arg("sigma_m") = 1e-3,
      py::arg("sigma_rad") = 1e-3,
      "k-fold cross-validation of SolveAxZb with contiguous folds: the pair RMS (rms_mm, rms_deg) "
      "of pairs predicted by X and Z fitted without them.");

  m.def(
      "CrossValidateRobotWorldHandEye",
      [](const CalibrationSession& session, int folds, bool estimate_kinematics) {
        calib::RobotWorldHandEyeOptions o;
        o.estimate_kinematics = estimate_kinematics;
        const calib::MarkerHeldOutError e =
            WithoutGil([&] { return calib::CrossValidateRobotWorldHandEye(session, folds, o); });
        return ToDict(e);
      },
      py::arg("session"), py::arg("folds") = 5, py::arg("estimate_kinematics") = false,
      "k-fold cross-validation of SolveRobotWorldHandEye with contiguous folds of samples: the "
      "RMS (mm) of the measured markers predicted by a fit without their samples.");

  m.def(
      "SuggestPoses",
      [](const CalibrationSession& session, const Eigen::Matrix4d& W_T_B,
         const Eigen::Matrix4d& H_T_M, const Eigen::MatrixXd& candidates, int count) {
        MOCOMP_THROW_UNLESS(
            candidates.cols() <= JointVector::MaxRowsAtCompileTime,
            "candidates: at most " << JointVector::MaxRowsAtCompileTime << " joints per row");
        std::vector<JointVector> c;
        for (Eigen::Index i = 0; i < candidates.rows(); ++i)
          c.push_back(candidates.row(i).transpose());
        calib::PoseSuggestionOptions o;
        o.count = count;
        const calib::PoseSuggestionSummary s = WithoutGil([&] {
          return calib::SuggestPoses(session, PoseFromMatrix(W_T_B), PoseFromMatrix(H_T_M), c, o);
        });
        const auto k = static_cast<Eigen::Index>(s.suggestions.size());
        Eigen::MatrixXd q(k, candidates.cols()), sB(k, 6), sM(k, 6);
        Eigen::VectorXd gain(k);
        std::vector<int> index;
        for (Eigen::Index i = 0; i < k; ++i) {
          const calib::PoseSuggestion& x = s.suggestions[i];
          index.push_back(x.candidate);
          q.row(i) = x.q.transpose();
          gain[i] = x.information_gain_nats;
          sB.row(i) = x.sigma_W_T_B.transpose();
          sM.row(i) = x.sigma_H_T_M.transpose();
        }
        py::dict d;
        d["sigma_W_T_B"] = s.sigma_W_T_B;
        d["sigma_H_T_M"] = s.sigma_H_T_M;
        d["candidate"] = index;
        d["q"] = q;
        d["information_gain_nats"] = gain;
        d["sigma_W_T_B_after"] = sB;
        d["sigma_H_T_M_after"] = sM;
        return d;
      },
      py::arg("session"), py::arg("W_T_B"), py::arg("H_T_M"), py::arg("candidates"),
      py::arg("count") = 5,
      "Which poses next (D-optimal): the `count` rows of `candidates` (K x n joint angles, rad) "
      "that shrink the registration's uncertainty most, greedily, for W_T_B and H_T_M fitted to "
      "`session`. Returns candidate (indices, in the order to take them), q, "
      "information_gain_nats, the sigmas now (sigma_W_T_B, sigma_H_T_M: m, rad) and after each "
      "suggestion (sigma_*_after, one row each).");

  py::class_<calib::SmootherResult>(
      m, "SmootherResult",
      "A smoothed session: estimate (a TrackingEstimate at the frame times, with P_pose) and "
      "summary (dict).")
      .def_readonly("estimate", &calib::SmootherResult::estimate)
      .def_property_readonly(
          "summary", [](const calib::SmootherResult& r) { return SmootherSummaryDict(r.summary); });

  m.def(
      "SmoothSession",
      [](const TrackingSession& session, double window_s, bool marginalize, double solve_every_s,
         bool compute_covariance, int max_iterations_per_step) {
        calib::WindowedSmootherOptions o;
        if (window_s > 0.0) o.window_s = window_s;
        o.marginalize = marginalize;
        o.solve_every_s = solve_every_s;
        o.compute_covariance = compute_covariance;
        o.max_iterations_per_step = max_iterations_per_step;
        py::gil_scoped_release release;
        return calib::SmoothSession(session, o);
      },
      py::arg("session"), py::arg("window_s") = 0.0, py::arg("marginalize") = true,
      py::arg("solve_every_s") = 0.0, py::arg("compute_covariance") = true,
      py::arg("max_iterations_per_step") = calib::WindowedSmootherOptions().max_iterations_per_step,
      "The windowed smoother over a session: a batch (window_s <= 0) or a fixed-lag window of "
      "window_s seconds, marginalising the states that leave (marginalize=False drops them), "
      "each step of the window solved with up to max_iterations_per_step iterations. Raises "
      "ValueError for invalid options.");

  m.def(
      "CrossCheckEkf",
      [](const TrackingEstimate& ekf, const calib::SmootherResult& smoother,
         const Eigen::Matrix4d& O_T_U, double probability, double max_disagreeing_fraction) {
        calib::CrossCheckOptions o;
        o.probability = probability;
        o.max_disagreeing_fraction = max_disagreeing_fraction;
        const calib::CrossCheckResult r =
            calib::CrossCheckEkf(ekf, smoother, PoseFromMatrix(O_T_U), o);
        py::dict d;
        d["flagged"] = r.flagged;
        d["message"] = r.message;
        d["difference_rms_mm"] = 1e3 * r.difference.rms_m;
        d["difference_max_mm"] = 1e3 * r.difference.max_m;
        d["difference_rms_deg"] = kDeg * r.difference.rms_rad;
        d["nd2_mean"] = r.nd2_mean;
        d["nd2_position_mean"] = r.nd2_position_mean;
        d["nd2_orientation_mean"] = r.nd2_orientation_mean;
        d["disagreeing_fraction"] = r.disagreeing_fraction;
        d["ekf_gated_fraction"] = r.ekf_gated_fraction;
        d["smoother_gated_fraction"] = r.smoother_gated_fraction;
        d["t_s"] = ToVector(r.t_s);
        d["nd2"] = ToVector(r.nd2);
        d["disagreeing_intervals"] = r.disagreeing_intervals;
        return d;
      },
      py::arg("ekf"), py::arg("smoother"), py::arg("O_T_U"), py::arg("probability") = 0.99,
      py::arg("max_disagreeing_fraction") = 0.05,
      "Compares the EKF's estimate with the smoother's, normalised by the covariance of their "
      "difference (P_ekf - P_smoother); flags the EKF where it disagrees beyond it.");
}

}  // namespace mocomp::bindings
