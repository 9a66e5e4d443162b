// Do the calibrations' sigmas hold? (issue 23, not a benchmark.) Over --seeds simulated
// sessions, the share of the errors against the truth that lie inside 1 and 2 of their reported
// sigmas, per block (every component of every seed counted): 68.3 % and 95.4 % if the sigmas are
// right. Blocks: W_T_B and H_T_M of the marker calibration (40 samples of the default
// calibration scenario), the kinematic corrections of the distributed error model (80 samples of
// an arm with 0.5 mm / 0.05 deg DH errors; the corrections the data determine), and the target
// platform's O_T_U, gravity and latency (12 s of the hand-held target from a setup off by 1.4 cm,
// 5.5 deg, 2 deg and 15 ms, as in the TargetCalibration tests; the sigmas of its default
// bootstrap and, beside them, the covariance's), and the time offset of two
// unsynchronised pose streams (sim::SimulatePoseStreams, 37 ms, 0.5 mm / 2 mrad noise) with its
// sigma from the cost's curvature and the one over 10 time windows.
//
//   build/bench/calibration_coverage_study [--seeds 100] [--target-seeds 100] [--offset-seeds 100]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/calib/target_calibration.h"
#include "mocomp/calib/time_offset_calibration.h"
#include "mocomp/core/se3.h"
#include "mocomp/sim/calibration_experiment.h"
#include "mocomp/sim/pose_streams.h"
#include "mocomp/sim/tracking_experiment.h"

namespace {

using namespace mocomp;  // NOLINT: a study program

struct Coverage {
  int n = 0, inside1 = 0, inside2 = 0;
  void Add(double error, double sigma) {
    const double z = std::abs(error) / sigma;
    ++n;
    inside1 += z < 1.0;
    inside2 += z < 2.0;
  }
  void Add(const Eigen::VectorXd& error, const Eigen::VectorXd& sigma) {
    for (Eigen::Index k = 0; k < error.size(); ++k) Add(error[k], sigma[k]);
  }
  std::string Shares() const {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f / %.1f %%", 100.0 * inside1 / n, 100.0 * inside2 / n);
    return text;
  }
  void Print(const char* block, int seeds) const {
    std::printf("| %s | %d | %d | %.1f %% | %.1f %% |\n", block, seeds, n, 100.0 * inside1 / n,
                100.0 * inside2 / n);
  }
};

// Translation, then the rotation error of the frame itself (the sigmas' right perturbation).
Vector6d PoseError(const Pose& estimate, const Pose& truth) {
  Vector6d e;
  e.head<3>() = estimate.translation() - truth.translation();
  e.tail<3>() = LogSo3(truth.linear().transpose() * estimate.linear());
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 100, target_seeds = 100, offset_seeds = 100;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seeds")) {
      seeds = std::atoi(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--target-seeds")) {
      target_seeds = std::atoi(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--offset-seeds")) {
      offset_seeds = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(
          stderr,
          "usage: calibration_coverage_study [--seeds N] [--target-seeds N] [--offset-seeds N]\n");
      return 2;
    }
  }
  if (seeds < 1 || target_seeds < 0 || offset_seeds < 0) {
    std::fprintf(stderr, "calibration_coverage_study: --seeds >= 1, the others >= 0\n");
    return 2;
  }
  Coverage W_T_B, H_T_M, dh, O_T_U, W_g, latency, offset, offset_windows;
  Coverage O_T_U_covariance, W_g_covariance, latency_curvature;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::CalibrationScenario sc;
    sc.bumped_samples = 0;
    sc.seed = static_cast<uint64_t>(seed);
    const sim::CalibrationData d = sim::SimulateCalibration(sc);
    const calib::RobotWorldHandEyeSummary r = calib::SolveRobotWorldHandEye(d.session);
    W_T_B.Add(PoseError(r.W_T_B, d.W_T_B), r.sigma_W_T_B);
    H_T_M.Add(PoseError(r.H_T_M, d.H_T_M), r.sigma_H_T_M);

    sc.num_samples = 80;
    sc.kinematic_error = true;
    const sim::CalibrationData k = sim::SimulateCalibration(sc);
    calib::RobotWorldHandEyeOptions o;
    o.estimate_kinematics = true;
    const calib::RobotWorldHandEyeSummary kin = calib::SolveRobotWorldHandEye(k.session, o);
    const Eigen::VectorXd truth = sim::TrueDhCorrections(k);
    for (Eigen::Index i = 0; i < kin.dh_correction.size(); ++i) {
      if (kin.sigma_dh_correction[i] == 0.0) continue;  // held fixed: not determined
      dh.Add(kin.dh_correction[i] - truth[i], kin.sigma_dh_correction[i]);
    }
  }
  for (int seed = 1; seed <= target_seeds; ++seed) {
    sim::TrackingScenario sc = sim::TrackingScenario::Default();
    sc.duration_s = 12.0;
    sc.phases.clear();
    sc.seed = static_cast<uint64_t>(seed);
    TrackingSession s = sim::SimulateTrackingSession(sc);
    const OtsImuEkfOptions truth = s.filter;
    s.filter.O_T_U = s.filter.O_T_U * MakePose({0.01, -0.005, 0.008}, {0.05, -0.03, 0.08});
    s.filter.W_g = ExpSo3({0.03, -0.02, 0.0}) * s.filter.W_g;
    s.filter.ots.latency_s = 0.015;
    const calib::TargetCalibrationSummary r = calib::CalibrateTarget(s);
    const Vector6d e = PoseError(r.O_T_U, truth.O_T_U);
    O_T_U.Add(e, r.sigma_O_T_U);
    W_g.Add(r.W_g - truth.W_g, r.sigma_W_g);
    latency.Add(r.latency_s - truth.ots.latency_s, r.sigma_latency_s);
    O_T_U_covariance.Add(e, r.covariance_sigma_O_T_U);
    W_g_covariance.Add(r.W_g - truth.W_g, r.covariance_sigma_W_g);
    latency_curvature.Add(r.latency_s - truth.ots.latency_s, r.curvature_sigma_latency_s);
    // A line per seed, so that a long run that is stopped still says what it found.
    std::fprintf(stderr,
                 "target platform seed %d: latency %+.3f ms, sigma %.3f (curvature %.3f); within "
                 "1 / 2 sigma so far: O_T_U %s, W_g %s, latency %s\n",
                 seed, 1e3 * (r.latency_s - truth.ots.latency_s), 1e3 * r.sigma_latency_s,
                 1e3 * r.curvature_sigma_latency_s, O_T_U.Shares().c_str(), W_g.Shares().c_str(),
                 latency.Shares().c_str());
  }
  for (int seed = 1; seed <= offset_seeds; ++seed) {
    const sim::PoseStreams s =
        sim::SimulatePoseStreams(0.037, 0.5e-3, 2e-3, static_cast<uint64_t>(seed));
    const calib::TimeOffsetSummary r = calib::SolveAxZbWithTimeOffset(s.A, s.B);
    offset.Add(r.offset_s - 0.037, r.sigma_offset_s);
    offset_windows.Add(r.offset_s - 0.037, r.sigma_offset_windows_s);
    if (seed % 10 == 0) std::fprintf(stderr, "time offset: %d of %d seeds\n", seed, offset_seeds);
  }
  std::printf(
      "| block | seeds | values | within 1 sigma | within 2 sigma |\n|---|---|---|---|---|\n");
  W_T_B.Print("W_T_B (marker calibration)", seeds);
  H_T_M.Print("H_T_M (marker calibration)", seeds);
  dh.Print("kinematic corrections (those determined)", seeds);
  if (target_seeds > 0) {
    O_T_U.Print("target platform O_T_U, bootstrap", target_seeds);
    W_g.Print("target platform W_g, bootstrap", target_seeds);
    latency.Print("target platform latency, bootstrap", target_seeds);
    O_T_U_covariance.Print("target platform O_T_U, covariance", target_seeds);
    W_g_covariance.Print("target platform W_g, covariance", target_seeds);
    latency_curvature.Print("target platform latency, the cost's curvature", target_seeds);
  }
  if (offset_seeds > 0) {
    offset.Print("time offset, sigma from the curvature", offset_seeds);
    offset_windows.Print("time offset, sigma over 10 time windows", offset_seeds);
  }
  std::printf(
      "\nExpected: 68.3 %% and 95.4 %%; with n values, one binomial sigma is about "
      "sqrt(0.68 * 0.32 / n).\n");
  return 0;
}
