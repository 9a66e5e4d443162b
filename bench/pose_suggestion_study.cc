// Which pose next (issue 23, not a benchmark): learning curves of the robot-world/hand-eye
// registration with poses chosen by calib::SuggestPoses against poses taken at random, on the
// simulator. Per seed: a session of 3 + 150 + 30 samples of the default calibration scenario
// (the arm at random configurations around its start; 0.1 / 0.3 mm marker noise); the first 3
// start both curves, the next 150 are the pool both draw from (random: in their order; suggested:
// the D-optimal one of those left, after a fit on the samples so far), the last 30 are held out
// and scored at their true, noise-free marker positions. Prints the median and worst over seeds
// of that held-out error against the number of samples, and the samples each needs to reach
// --target mm.
//
//   build/bench/pose_suggestion_study [--seeds 10] [--max-samples 40] [--target 0.1]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mocomp/calib/cross_validation.h"
#include "mocomp/calib/pose_suggestion.h"
#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/sim/calibration_experiment.h"

namespace {

using mocomp::CalibrationSession;
using mocomp::JointVector;
namespace calib = mocomp::calib;

constexpr int kStart = 3, kPool = 150, kTest = 30;

// Held-out error (mm) after each sample count from kStart to max_samples.
std::vector<double> Curve(const CalibrationSession& all, const CalibrationSession& truth_test,
                          int max_samples, bool suggested) {
  std::vector<int> taken;
  for (int i = 0; i < kStart; ++i) taken.push_back(i);
  std::vector<int> pool;
  for (int i = kStart; i < kStart + kPool; ++i) pool.push_back(i);
  std::vector<double> out;
  while (true) {
    const CalibrationSession fit_on = calib::SamplesAt(all, taken);
    const calib::RobotWorldHandEyeSummary s = calib::SolveRobotWorldHandEye(fit_on);
    out.push_back(1e3 * calib::MarkerPredictionRms(truth_test, s.W_T_B, s.H_T_M));
    if (static_cast<int>(taken.size()) >= max_samples) break;
    size_t next = 0;
    if (suggested) {
      std::vector<JointVector> candidates;
      for (int i : pool) candidates.push_back(all.samples[i].q);
      calib::PoseSuggestionOptions o;
      o.count = 1;
      next = calib::SuggestPoses(fit_on, s.W_T_B, s.H_T_M, candidates, o).suggestions[0].candidate;
    }
    taken.push_back(pool[next]);
    pool.erase(pool.begin() + static_cast<long>(next));
  }
  return out;
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

// The first sample count whose error is at or below `target` and stays there (max_samples + 1
// when it never does).
int SamplesToReach(const std::vector<double>& curve, double target) {
  int n = static_cast<int>(curve.size());
  while (n > 0 && curve[n - 1] <= target) --n;
  return kStart + n;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10, max_samples = 40;
  double target_mm = 0.1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seeds"))
      seeds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--max-samples"))
      max_samples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--target"))
      target_mm = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr,
                   "usage: pose_suggestion_study [--seeds N] [--max-samples N] "
                   "[--target MM]\n");
      return 2;
    }
  }
  if (seeds < 1 || max_samples <= kStart || max_samples > kStart + kPool || !(target_mm > 0)) {
    std::fprintf(stderr, "pose_suggestion_study: seeds >= 1, %d < max-samples <= %d, target > 0\n",
                 kStart, kStart + kPool);
    return 2;
  }
  std::vector<std::vector<double>> random, suggested;
  std::vector<double> reach_random, reach_suggested;
  for (int seed = 1; seed <= seeds; ++seed) {
    mocomp::sim::CalibrationScenario sc;
    sc.num_samples = kStart + kPool + kTest;
    sc.bumped_samples = 0;
    sc.seed = static_cast<uint64_t>(seed);
    const CalibrationSession all = mocomp::sim::SimulateCalibration(sc).session;
    mocomp::sim::CalibrationScenario exact = sc;
    exact.robot.ots.noise_lateral_m = exact.robot.ots.noise_along_m = 0.0;
    const CalibrationSession truth = calib::SubsetOfSamples(
        mocomp::sim::SimulateCalibration(exact).session, kStart + kPool, sc.num_samples);
    random.push_back(Curve(all, truth, max_samples, false));
    suggested.push_back(Curve(all, truth, max_samples, true));
    reach_random.push_back(SamplesToReach(random.back(), target_mm));
    reach_suggested.push_back(SamplesToReach(suggested.back(), target_mm));
    std::fprintf(stderr, "seed %d: %g mm needs %g samples at random, %g suggested\n", seed,
                 target_mm, reach_random.back(), reach_suggested.back());
  }
  std::printf("Held-out marker error at the true positions (mm), median (worst) of %d seeds:\n\n",
              seeds);
  std::printf("| samples | random | suggested (D-optimal) |\n|---|---|---|\n");
  for (int n : {3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30, 40, 60, 80, 100, 150}) {
    if (n > max_samples) break;
    std::vector<double> r, s;
    for (int k = 0; k < seeds; ++k) {
      r.push_back(random[k][n - kStart]);
      s.push_back(suggested[k][n - kStart]);
    }
    std::printf("| %d | %.3f (%.3f) | %.3f (%.3f) |\n", n, Quantile(r, 0.5), Quantile(r, 1.0),
                Quantile(s, 0.5), Quantile(s, 1.0));
  }
  std::printf(
      "\nSamples to reach %.3g mm and stay below it (median (worst); %d = not within %d):"
      " random %g (%g), suggested %g (%g)\n",
      target_mm, max_samples + 1, max_samples, Quantile(reach_random, 0.5),
      Quantile(reach_random, 1.0), Quantile(reach_suggested, 0.5), Quantile(reach_suggested, 1.0));
  return 0;
}
