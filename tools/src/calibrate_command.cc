#include "calibrate_command.h"
#include "suggest_poses.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "mocomp/calib/cross_validation.h"
#include "mocomp/calib/io/calibration_io.h"
#include "mocomp/calib/io/tabb.h"
#include "mocomp/calib/pose_pair_calibration.h"
#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/calib/target_calibration.h"
#include "mocomp/calib/time_offset_calibration.h"
#include "mocomp/core/check.h"
#include "mocomp/core/repeated_stamps.h"
#include "mocomp/core/se3.h"
#include "mocomp/io/calibration_session_io.h"
#include "mocomp/io/session_io.h"
#include "mocomp/offline/tracking_evaluation.h"

namespace mocomp::tools {
namespace {

// Cross-validation folds, contiguous: 3 samples (or pairs) per fold at least.
constexpr int kFolds = 5;

// The learning curve's sizes: 3 per fold, doubling, and all n.
std::vector<int> LearningCurveSizes(int n) {
  std::vector<int> sizes;
  for (int k = 3 * kFolds; k < n; k *= 2) sizes.push_back(k);
  sizes.push_back(n);
  return sizes;
}

constexpr double kDeg = 180.0 / M_PI;

// A registration: W_T_B and H_T_M, and the kinematics that go with it (empty: the session's).
struct Registration {
  const char* name;
  Pose W_T_B, H_T_M;
  std::vector<DhJoint> chain;
};

// The marker prediction RMS (mm) of each registration on `score`.
void PrintPredictionRms(const std::string& what, const CalibrationSession& score,
                        const std::vector<Registration>& registrations, std::ostream& out) {
  out << "\n  marker prediction RMS " << what << " (mm):\n";
  for (const Registration& r : registrations) {
    out << "    " << std::setw(16) << std::left << r.name << std::right
        << 1e3 * calib::MarkerPredictionRms(score, r.W_T_B, r.H_T_M,
                                            r.chain.empty() ? nullptr : &r.chain)
        << "\n";
  }
}

struct CalibrationRun {
  calib::RobotWorldHandEyeSummary summary;
  size_t num_fitted = 0;  // samples [0, num_fitted) calibrate, the rest are held out
  std::vector<Registration> registrations;  // ours, then OpenCV's closed forms that succeeded
};

// Calibrates on the first (1 - holdout) of the samples and prints ours and, optionally,
// OpenCV's closed forms with their errors on the held-out rest.
CalibrationRun Calibrate(const CalibrationSession& all, double holdout, bool compare_opencv,
                         bool kinematics, bool learning_curve, std::ostream& out) {
  const size_t n = all.samples.size();
  const size_t n_fit = holdout > 0.0 ? static_cast<size_t>(std::lround(n * (1.0 - holdout))) : n;
  MOCOMP_THROW_UNLESS(n_fit >= 3 && (holdout == 0.0 || n_fit < n),
                      "--holdout " << holdout << " leaves " << n_fit << " of " << n
                                   << " samples to calibrate and " << n - n_fit << " to test");
  const CalibrationSession fit = calib::SubsetOfSamples(all, 0, n_fit);
  const CalibrationSession test = calib::SubsetOfSamples(all, n_fit, n);
  CalibrationRun run;
  run.num_fitted = n_fit;
  calib::RobotWorldHandEyeOptions options;
  options.estimate_kinematics = kinematics;
  run.summary = calib::SolveRobotWorldHandEye(fit, options);
  const calib::RobotWorldHandEyeSummary& s = run.summary;
  if (kinematics) {
    // The registration alone beside it, so that the gain of the corrections shows.
    const calib::RobotWorldHandEyeSummary rigid = calib::SolveRobotWorldHandEye(fit);
    run.registrations.push_back({"mocomp + kinem.", s.W_T_B, s.H_T_M, s.chain});
    run.registrations.push_back({"mocomp (Ceres)", rigid.W_T_B, rigid.H_T_M, {}});
  } else {
    run.registrations.push_back({"mocomp (Ceres)", s.W_T_B, s.H_T_M, {}});
  }
  out << std::fixed << std::setprecision(4);
  out << "mocomp calibrate: " << n_fit << " samples" << (holdout > 0 ? ", " : "")
      << (holdout > 0 ? std::to_string(n - n_fit) + " held out" : "") << "; start " << s.start
      << ", " << (s.converged ? "converged" : "NOT converged") << " in " << s.iterations
      << " iterations\n";
  out << "  W_T_B translation [" << s.W_T_B.translation().transpose() << "] m, sigma "
      << 1e3 * s.sigma_W_T_B.head<3>().transpose() << " mm, "
      << kDeg * s.sigma_W_T_B.tail<3>().transpose() << " deg\n  H_T_M translation ["
      << s.H_T_M.translation().transpose() << "] m, sigma "
      << 1e3 * s.sigma_H_T_M.head<3>().transpose() << " mm, "
      << kDeg * s.sigma_H_T_M.tail<3>().transpose() << " deg\n  residual RMS "
      << 1e3 * s.rms_residual_m << " mm, max " << 1e3 * s.max_residual_m << " mm; outlier samples:";
  for (int i : s.outlier_samples) out << " " << i;
  out << (s.outlier_samples.empty() ? " none" : "")
      << "\n  marker noise from the data: " << std::setprecision(2) << s.noise_scale
      << " x the session's (" << 1e3 * s.noise_scale * fit.ots.noise_lateral_m << " mm across, "
      << 1e3 * s.noise_scale * fit.ots.noise_along_m << " mm along the line of sight)\n"
      << std::setprecision(4);
  if (fit.samples.size() >= 3 * kFolds) {
    run.summary.held_out = calib::CrossValidateRobotWorldHandEye(fit, kFolds, options);
    out << "  held out (" << kFolds << " contiguous folds, what to expect on new poses): marker "
        << "RMS " << 1e3 * s.held_out.rms_m << " mm\n";
  } else {
    out << "  held out: not computed (" << 3 * kFolds << " or more samples are needed)\n";
  }
  if (learning_curve) {
    const std::vector<int> sizes = LearningCurveSizes(static_cast<int>(fit.samples.size()));
    out << "  learning curve (samples taken evenly along the session, " << kFolds
        << "-fold held-out marker RMS):\n";
    for (const calib::MarkerLearningCurvePoint& c :
         calib::RobotWorldHandEyeLearningCurve(fit, sizes, kFolds, options)) {
      out << "    " << std::setw(6) << c.samples << " samples: " << 1e3 * c.held_out.rms_m
          << " mm\n";
    }
  }
  for (const auto& w : s.warnings) out << "  warning: " << w << "\n";
  if (kinematics) {
    out << "  kinematic corrections (da mm, dalpha deg, dd mm, dtheta deg per joint; 0 held "
           "fixed):\n";
    for (Eigen::Index i = 0; 4 * i + 3 < s.dh_correction.size(); ++i) {
      const auto c = s.dh_correction.segment<4>(4 * i);
      out << "    joint " << i + 1 << ": " << 1e3 * c[0] << " " << kDeg * c[1] << " " << 1e3 * c[2]
          << " " << kDeg * c[3] << "\n";
    }
  }
  const CalibrationSession& score = test.samples.empty() ? fit : test;
  const char* on = test.samples.empty() ? "calibration samples" : "held-out samples";
  if (compare_opencv) {
    for (const char* method : {"shah", "li"}) {
      Registration r{std::string(method) == "shah" ? "opencv shah" : "opencv li", {}, {}, {}};
      if (calib::ClosedFormRobotWorldHandEye(fit, method, &r.W_T_B, &r.H_T_M)) {
        run.registrations.push_back(r);
      } else {
        out << "  opencv " << method << ": failed\n";
      }
    }
  }
  PrintPredictionRms(std::string("on the ") + on, score, run.registrations, out);
  return run;
}

}  // namespace

// Pose pairs A_i X = Z B_i from the Tabb folder or from two pose streams (TUM or CSV columns
// t,x,y,z,qx,qy,qz,qw), with an unknown time offset between the streams when asked.
void CalibratePosePairs(const std::string& tabb, const std::string& a_path,
                        const std::string& b_path, bool invert_a, bool invert_b, bool time_offset,
                        bool compare_opencv, bool learning_curve, int bootstrap,
                        const std::string& out_path) {
  calib::PosePairProblem p;
  calib::PosePairSummary s;
  std::unique_ptr<calib::TimeOffsetSummary> t;
  std::unique_ptr<calib::PoseStreamsRead> streams;
  if (!tabb.empty()) {
    const calib::TabbData d = calib::ReadTabb(tabb);
    p = d.pairs;
    p.sigma_m = 5e-3;  // the data fit to about 10 mm / 0.3 deg
    p.sigma_rad = 5e-3;
    s = calib::SolveAxZb(p);
    const PoseDistance dX = Distance(s.X, d.X_reference), dZ = Distance(s.Z, d.Z_reference);
    std::cout << std::fixed << std::setprecision(3) << "mocomp calibrate (Tabb, " << p.A.size()
              << " pairs): against the authors' reference X " << 1e3 * dX.translation_m << " mm "
              << kDeg * dX.rotation_rad << " deg, Z " << 1e3 * dZ.translation_m << " mm "
              << kDeg * dZ.rotation_rad << " deg\n";
    const auto ref = calib::AxZbResidualRms(p, d.X_reference, d.Z_reference);
    std::cout << "  reference: pair RMS " << 1e3 * ref.first << " mm, " << kDeg * ref.second
              << " deg\n";
  } else {
    std::vector<StampedPose> A = io::ReadTum(a_path), B = io::ReadTum(b_path);
    streams = std::make_unique<calib::PoseStreamsRead>();
    streams->a_repeated_stamps_merged = MergeRepeatedStamps(&A);
    streams->b_repeated_stamps_merged = MergeRepeatedStamps(&B);
    streams->a_poses = static_cast<int>(A.size());
    streams->b_poses = static_cast<int>(B.size());
    for (const auto& [name, n] : {std::pair{a_path, streams->a_repeated_stamps_merged},
                                  std::pair{b_path, streams->b_repeated_stamps_merged}}) {
      if (n > 0) {
        std::cout << "mocomp calibrate: " << name << ": " << n
                  << " rows with the previous row's time stamp merged into it (their mean)\n";
      }
    }
    if (invert_a)
      for (StampedPose& x : A) x.T = Inverse(x.T);
    if (invert_b)
      for (StampedPose& x : B) x.T = Inverse(x.T);
    if (time_offset) {
      calib::TimeOffsetOptions to;
      to.bootstrap_replicates = bootstrap;
      t = std::make_unique<calib::TimeOffsetSummary>(calib::SolveAxZbWithTimeOffset(A, B, to));
      s = t->calibration;
      p.sigma_m = t->sigma_m;
      p.sigma_rad = t->sigma_rad;
      for (const StampedPose& x : A) {
        Pose b;
        if (!TruthAt(B, x.t_s + t->offset_s, &b)) continue;
        p.A.push_back(x.T);
        p.B.push_back(b);
      }
      std::cout << std::fixed << std::setprecision(4) << "mocomp calibrate (" << A.size() << " and "
                << B.size() << " poses, not synchronised): time offset " << t->offset_s << " +- "
                << t->sigma_offset_s << " s (speed profiles: " << t->correlation_offset_s
                << " s, correlation " << std::setprecision(3) << t->correlation_peak << ")\n"
                << "  sigma of the offset: " << std::setprecision(2) << 1e3 * t->sigma_offset_s
                << " ms from the cost's curvature, " << 1e3 * t->sigma_offset_windows_s
                << " ms over " << t->window_offsets_s.size() << " time windows";
      if (!t->bootstrap_offsets_s.empty()) {
        std::cout << ", " << 1e3 * t->sigma_offset_bootstrap_s << " ms from a block bootstrap ("
                  << t->bootstrap_offsets_s.size() << " replicates)";
      }
      std::cout << "\n"
                << std::setprecision(3) << "  taken as synchronised: pair RMS "
                << 1e3 * t->without_offset.rms_translation_m << " mm, "
                << kDeg * t->without_offset.rms_rotation_rad << " deg\n";
    } else {
      for (const StampedPose& x : A) {
        Pose b;
        if (!TruthAt(B, x.t_s, &b)) continue;
        p.A.push_back(x.T);
        p.B.push_back(b);
      }
      s = calib::SolveAxZb(p);
      std::cout << "mocomp calibrate (" << p.A.size() << " pose pairs)\n";
    }
  }
  if (p.A.size() >= 3 * kFolds) s.held_out = calib::CrossValidateAxZb(p, kFolds);
  std::cout << std::fixed << std::setprecision(3) << "  ours (Ceres): pair RMS "
            << 1e3 * s.rms_translation_m << " mm, " << kDeg * s.rms_rotation_rad << " deg; "
            << s.outliers.size() << " outlier pairs; "
            << (s.converged ? "converged" : "NOT converged") << "\n  noise per pair (per axis, "
            << "whitened with"
            << "): " << 1e3 * s.sigma_m << " mm, " << kDeg * s.sigma_rad << " deg\n";
  for (const auto& [name, sigma] :
       {std::pair<const char*, const Vector6d*>{"X", &s.sigma_X}, {"Z", &s.sigma_Z}}) {
    std::cout << "  1-sigma of " << name << ": " << std::setprecision(2) << 1e3 * (*sigma)[0]
              << ", " << 1e3 * (*sigma)[1] << ", " << 1e3 * (*sigma)[2] << " mm; "
              << kDeg * (*sigma)[3] << ", " << kDeg * (*sigma)[4] << ", " << kDeg * (*sigma)[5]
              << " deg\n"
              << std::setprecision(3);
  }
  for (const auto& [name, obs] :
       {std::pair<const char*, const calib::TranslationObservability*>{"X", &s.X_translation},
        {"Z", &s.Z_translation}}) {
    std::cout << "  " << name << "'s translation least determined along (" << std::setprecision(2)
              << obs->weakest_direction.x() << ", " << obs->weakest_direction.y() << ", "
              << obs->weakest_direction.z() << "): " << 1e3 * obs->weakest_sigma_m
              << " mm, across it " << 1e3 * obs->across_sigma_m << " mm\n"
              << std::setprecision(3);
  }
  std::cout << "  condition number (correlations of X and Z): " << std::setprecision(1)
            << s.condition_number << std::setprecision(3) << "\n";
  if (s.held_out.folds > 0) {
    std::cout << "  held out (" << s.held_out.folds << " contiguous folds, what to expect on new "
              << "poses): pair RMS " << 1e3 * s.held_out.rms_translation_m << " mm, "
              << kDeg * s.held_out.rms_rotation_rad << " deg\n";
  } else {
    std::cout << "  held out: not computed (" << 3 * kFolds << " or more pairs are needed)\n";
  }
  if (learning_curve) {
    const std::vector<int> sizes = LearningCurveSizes(static_cast<int>(p.A.size()));
    std::cout << "  learning curve (pairs taken evenly along the data, " << kFolds
              << "-fold held-out pair RMS):\n";
    for (const calib::LearningCurvePoint& c : calib::AxZbLearningCurve(p, sizes, kFolds)) {
      std::cout << "    " << std::setw(6) << c.pairs << " pairs: " << std::setprecision(2)
                << 1e3 * c.held_out.rms_translation_m << " mm, "
                << kDeg * c.held_out.rms_rotation_rad << " deg\n"
                << std::setprecision(3);
    }
  }
  for (const std::string& w : s.warnings) std::cout << "  WARNING: " << w << "\n";
  for (int i : s.outliers) {
    std::cout << "  outlier pair " << i << ": " << std::setprecision(1) << s.pair_normalised[i]
              << " sigma (" << std::setprecision(2) << 1e3 * s.pair_translation_m[i] << " mm, "
              << kDeg * s.pair_rotation_rad[i] << " deg)\n"
              << std::setprecision(3);
  }
  if (compare_opencv) {
    for (const char* m : {"shah", "li"}) {
      Pose X, Z;
      if (!calib::ClosedFormAxZb(p.A, p.B, m, &X, &Z)) {
        std::cout << "  opencv " << m << ": failed\n";
        continue;
      }
      const auto cv = calib::AxZbResidualRms(p, X, Z);
      std::cout << "  opencv " << m << ": pair RMS " << 1e3 * cv.first << " mm, "
                << kDeg * cv.second << " deg\n";
    }
  }
  const std::filesystem::path out(out_path);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  calib::WritePosePairResult(out_path, s, t.get(), streams.get());
  std::cout << "wrote " << out_path << "\n";
}

// The target platform from a hand-moved tracking session; optionally the session again with
// the calibrated setup.
void CalibrateTargetSession(const std::string& dir, const calib::TargetCalibrationOptions& o,
                            const std::string& out_path, const std::string& write_session) {
  TrackingSession s = io::ReadSession(dir, /*read_truth=*/false);
  const calib::TargetCalibrationSummary r = calib::CalibrateTarget(s, o);
  const Eigen::Vector3d t = r.O_T_U.translation();
  std::cout << std::fixed << std::setprecision(4) << "mocomp calibrate (target platform, "
            << r.states << " states): " << (r.converged ? "converged" : "NOT converged")
            << "\n  O_T_U translation [" << t.transpose() << "] m, sigma "
            << 1e3 * r.sigma_O_T_U.head<3>().transpose() << " mm; rotation sigma "
            << kDeg * r.sigma_O_T_U.tail<3>().transpose() << " deg\n  W_g [" << r.W_g.transpose()
            << "] m/s^2, sigma " << r.sigma_W_g.transpose() << "\n  latency " << 1e3 * r.latency_s
            << " ms, sigma " << 1e3 * r.sigma_latency_s << " ms\n  sigmas from the "
            << (r.sigma_method == "bootstrap"
                    ? "bootstrap (" + std::to_string(r.bootstrap_replicates) + " replicates)"
                    : std::string("covariance (the problem as linear: --bootstrap N)"))
            << "\n  marker residual RMS " << 1e3 * r.marker_rms_m << " mm, " << r.markers_gated
            << " markers gated as outliers\n";
  for (const auto& w : r.warnings) std::cout << "  warning: " << w << "\n";
  const std::filesystem::path out(out_path);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  calib::WriteTargetCalibrationResult(out_path, r);
  std::cout << "wrote " << out_path << "\n";
  if (!write_session.empty()) {
    s.filter.O_T_U = r.O_T_U;
    s.filter.W_g = r.W_g;
    s.filter.ots.latency_s = r.latency_s;
    s.filter.target = r.target;
    io::WriteSession(write_session, s);
    std::cout << "wrote " << write_session << " (the session with the calibrated setup)\n";
  }
}

void AddCalibrateCommand(CLI::App& app) {
  struct Args {
    std::string session, out, tabb, a_poses, b_poses, target_session, write_session;
    bool unknown_geometry = false, no_latency = false;
    double holdout = 0.0;
    bool compare_opencv = false, kinematics = false, invert_a = false, invert_b = false,
         time_offset = false, learning_curve = false;
    int bootstrap = 0;
    SuggestArgs suggest;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Robot-world/hand-eye calibration: W_T_B and H_T_M from a calibration session, "
      "or X and Z of A_i X = Z B_i from pose pairs");
  auto* session = cmd->add_option("--session", a->session,
                                  "Calibration session (config.yaml, samples.csv, ots.csv)");
  auto* tabb = cmd->add_option("--tabb", a->tabb, "Pose pairs of the Tabb data set (folder)");
  auto* a_poses =
      cmd->add_option("--a-poses", a->a_poses, "Pose stream A (TUM, or CSV t,x,y,z,qx,qy,qz,qw)");
  cmd->add_option("--b-poses", a->b_poses, "Pose stream B, paired with A by time (interpolated)")
      ->needs(a_poses);
  cmd->add_flag("--invert-a", a->invert_a, "Use the inverses of A's poses")->needs(a_poses);
  cmd->add_flag("--invert-b", a->invert_b, "Use the inverses of B's poses")->needs(a_poses);
  cmd->add_flag("--time-offset", a->time_offset,
                "The streams are not synchronised: estimate the offset of B against A too")
      ->needs(a_poses);
  auto* bootstrap =
      cmd->add_option(
             "--bootstrap", a->bootstrap,
             "--time-offset: also a block bootstrap of the offset over its 10 time windows with "
             "N replicates (each costs one refinement); --target-session: the sigmas from a "
             "parametric bootstrap of N replicates (three solves each; default 20, 0: from the "
             "covariance, which takes the problem as linear near the solution)")
          ->check(CLI::Range(0, 10000));
  auto* target =
      cmd->add_option("--target-session", a->target_session,
                      "A tracking session with the target moved by hand: calibrate O_T_U, "
                      "gravity and the OTS latency");
  cmd->add_flag("--unknown-geometry", a->unknown_geometry,
                "--target-session: estimate the marker geometry too (O from markers 0, 1, 2)")
      ->needs(target);
  cmd->add_flag("--no-latency", a->no_latency, "--target-session: keep the session's latency")
      ->needs(target);
  cmd->add_option("--write-session", a->write_session,
                  "--target-session: write the session again with the calibrated setup")
      ->needs(target);
  session->excludes(tabb)->excludes(a_poses)->excludes(target);
  tabb->excludes(a_poses)->excludes(target);
  a_poses->excludes(target);
  cmd->add_option("--out", a->out, "Result YAML")->required();
  cmd->add_option("--holdout", a->holdout,
                  "--session: fraction of the samples (the last ones) held out")
      ->check(CLI::Range(0.0, 0.9))
      ->needs(session);
  cmd->add_flag("--compare-opencv", a->compare_opencv,
                "--session, pose pairs: print OpenCV's SHAH and LI beside ours")
      ->excludes(target);
  cmd->add_flag("--learning-curve", a->learning_curve,
                "--session, pose pairs: the held-out error against the number of samples or "
                "pairs (do more help?)")
      ->excludes(target);
  cmd->add_flag("--kinematics", a->kinematics,
                "--session: estimate DH and joint-offset corrections too (priors 0.5 mm, "
                "0.05 deg)")
      ->needs(session);
  auto* suggest =
      cmd->add_option("--suggest", a->suggest.count,
                      "--session: list the N configurations that shrink the registration's "
                      "uncertainty most (D-optimal), each with the sigma expected after it")
          ->check(CLI::Range(1, 1000))
          ->needs(session);
  cmd->add_option("--candidates", a->suggest.candidates,
                  "--suggest: candidate configurations (samples.csv format: sample,q1..qN, rad)")
      ->needs(suggest);
  cmd->add_option("--sample-candidates", a->suggest.sample,
                  "--suggest without --candidates: how many to sample")
      ->check(CLI::Range(1, 100000))
      ->needs(suggest);
  cmd->add_option("--candidate-range", a->suggest.range,
                  "--suggest: sample inside the joints' range over the session (+- 0.1 rad) or "
                  "inside the joint limits")
      ->check(CLI::IsMember({"session", "limits"}))
      ->needs(suggest);
  cmd->add_option("--workspace", a->suggest.workspace,
                  "--suggest: keep sampled candidates whose hand lies in this box of the base "
                  "frame: x0 y0 z0 x1 y1 z1 (m)")
      ->expected(6)
      ->needs(suggest);
  cmd->add_option("--suggest-out", a->suggest.out,
                  "--suggest: write the suggestions (samples.csv format)")
      ->needs(suggest);
  cmd->callback([a, bootstrap]() {
    MOCOMP_THROW_UNLESS(bootstrap->count() == 0 || a->time_offset || !a->target_session.empty(),
                        "calibrate: --bootstrap needs --time-offset or --target-session");
    MOCOMP_THROW_UNLESS(a->bootstrap != 1,
                        "calibrate: --bootstrap takes 0 or 2 or more replicates");
    if (!a->target_session.empty()) {
      calib::TargetCalibrationOptions o;
      o.estimate_geometry = a->unknown_geometry;
      o.estimate_latency = !a->no_latency;
      if (bootstrap->count() > 0) o.bootstrap_replicates = a->bootstrap;
      CalibrateTargetSession(a->target_session, o, a->out, a->write_session);
      return;
    }
    if (a->session.empty()) {
      MOCOMP_THROW_UNLESS(!a->tabb.empty() || (!a->a_poses.empty() && !a->b_poses.empty()),
                          "calibrate: give --session DIR, --tabb DIR, --target-session DIR, or "
                          "--a-poses and --b-poses");
      CalibratePosePairs(a->tabb, a->a_poses, a->b_poses, a->invert_a, a->invert_b, a->time_offset,
                         a->compare_opencv, a->learning_curve, a->bootstrap, a->out);
      return;
    }
    const CalibrationSession p = io::ReadCalibrationSession(a->session);
    const CalibrationRun run =
        Calibrate(p, a->holdout, a->compare_opencv, a->kinematics, a->learning_curve, std::cout);
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    calib::WriteCalibrationResult(a->out, run.summary);
    std::cout << "wrote " << a->out << "\n";
    if (a->suggest.count > 0) SuggestNextPoses(p, run.summary, a->suggest, std::cout);
  });
}

void RunCalibrationCommand(const sim::CalibrationScenario& sc, const std::string& out_dir,
                           std::ostream& out) {
  const sim::CalibrationData d = sim::SimulateCalibration(sc);
  const CalibrationSession& p = d.session;
  io::WriteCalibrationSession(out_dir + "/session", p);
  calib::RobotWorldHandEyeSummary truth;
  truth.W_T_B = d.W_T_B;
  truth.H_T_M = d.H_T_M;
  truth.start = "truth";
  calib::WriteCalibrationResult(out_dir + "/truth.yaml", truth);
  out << "mocomp calibration experiment: " << sc.num_samples << " samples"
      << (sc.kinematic_error ? ", DH errors of 0.5 mm and 0.05 deg (1 sigma)" : "")
      << ", bumped samples:";
  for (int i : d.bumped) out << " " << i;
  out << "\nwrote " << out_dir << "/session and " << out_dir << "/truth.yaml\n\n";
  const CalibrationRun run = Calibrate(p, 0.2, true, sc.kinematic_error, false, out);
  const calib::RobotWorldHandEyeSummary& s = run.summary;
  // The held-out markers at their true positions: what a registration can predict.
  sim::CalibrationScenario exact = sc;
  exact.robot.ots.noise_lateral_m = exact.robot.ots.noise_along_m = 0.0;
  exact.bumped_samples = 0;
  const CalibrationSession held = calib::SubsetOfSamples(sim::SimulateCalibration(exact).session,
                                                         run.num_fitted, p.samples.size());
  PrintPredictionRms("of the held-out markers against their true positions", held,
                     run.registrations, out);
  const PoseDistance eB = Distance(s.W_T_B, d.W_T_B), eM = Distance(s.H_T_M, d.H_T_M);
  out << std::setprecision(4) << "\n  error against the truth: W_T_B " << 1e3 * eB.translation_m
      << " mm, " << kDeg * eB.rotation_rad << " deg; H_T_M " << 1e3 * eM.translation_m << " mm, "
      << kDeg * eM.rotation_rad << " deg\n";
  calib::WriteCalibrationResult(out_dir + "/calibration.yaml", s);
  out << "wrote " << out_dir << "/calibration.yaml\n";
}

}  // namespace mocomp::tools
