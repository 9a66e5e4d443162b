#include "calibrate_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/io/calibration_io.h"

namespace mocomp::tools {
namespace {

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
                         bool kinematics, std::ostream& out) {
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
      << 1e3 * s.sigma_W_T_B.head<3>().transpose() << " mm, " << kDeg * s.sigma_W_T_B.tail<3>().transpose()
      << " deg\n  H_T_M translation [" << s.H_T_M.translation().transpose() << "] m, sigma "
      << 1e3 * s.sigma_H_T_M.head<3>().transpose() << " mm, " << kDeg * s.sigma_H_T_M.tail<3>().transpose()
      << " deg\n  residual RMS " << 1e3 * s.rms_residual_m << " mm, max " << 1e3 * s.max_residual_m
      << " mm; outlier samples:";
  for (int i : s.outlier_samples) out << " " << i;
  out << (s.outlier_samples.empty() ? " none" : "") << "\n";
  for (const auto& w : s.warnings) out << "  warning: " << w << "\n";
  if (kinematics) {
    out << "  kinematic corrections (da mm, dalpha deg, dd mm, dtheta deg per joint; 0 held fixed):\n";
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

void AddCalibrateCommand(CLI::App& app) {
  struct Args {
    std::string session, out;
    double holdout = 0.0;
    bool compare_opencv = false, kinematics = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Robot-world/hand-eye calibration (W_T_B, H_T_M)");
  cmd->add_option("--session", a->session, "Calibration session (config.yaml, samples.csv, ots.csv)")
      ->required();
  cmd->add_option("--out", a->out, "Result YAML")->required();
  cmd->add_option("--holdout", a->holdout, "Fraction of the samples (the last ones) held out")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_flag("--compare-opencv", a->compare_opencv, "Print OpenCV's SHAH and LI beside ours");
  cmd->add_flag("--kinematics", a->kinematics,
                "Estimate DH and joint-offset corrections too (priors 0.5 mm, 0.05 deg)");
  cmd->callback([a]() {
    const CalibrationSession p = io::ReadCalibrationSession(a->session);
    const CalibrationRun run = Calibrate(p, a->holdout, a->compare_opencv, a->kinematics, std::cout);
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    io::WriteCalibrationResult(a->out, run.summary);
    std::cout << "wrote " << a->out << "\n";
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
  io::WriteCalibrationResult(out_dir + "/truth.yaml", truth);
  out << "mocomp calibration experiment: " << sc.num_samples << " samples"
      << (sc.kinematic_error ? ", DH errors of 0.5 mm and 0.05 deg (1 sigma)" : "")
      << ", bumped samples:";
  for (int i : d.bumped) out << " " << i;
  out << "\nwrote " << out_dir << "/session and " << out_dir << "/truth.yaml\n\n";
  const CalibrationRun run = Calibrate(p, 0.2, true, sc.kinematic_error, out);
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
  io::WriteCalibrationResult(out_dir + "/calibration.yaml", s);
  out << "wrote " << out_dir << "/calibration.yaml\n";
}

}  // namespace mocomp::tools
