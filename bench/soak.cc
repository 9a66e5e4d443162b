// The soak (issue 20, not a unit test): one hour of the closed loop (the main job's hand-held
// motion with partial occlusions every minute, predictive mode) and one hour of the EKF on a
// simulated session, sample by sample. Prints the peak resident memory at 10 and at 60 minutes
// of simulated time, whether the covariance stayed symmetric positive definite, and the holds.
//
//   build/bench/soak [--minutes 60]        (about 6 minutes on one core of the dev machine)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include <Eigen/Eigenvalues>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/sim/motion_compensation_experiment.h"
#include "mocomp/sim/tracking_experiment.h"

namespace {

// The peak resident set size of this process so far (MiB).
double PeakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The resident set size now (MiB), from /proc/self/status.
double RssMiB() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  }
  return -1.0;
}

bool CovarianceOk(const mocomp::Matrix21d& P) {
  const double scale = P.cwiseAbs().maxCoeff();
  const Eigen::SelfAdjointEigenSolver<mocomp::Matrix21d> eig(P, Eigen::EigenvaluesOnly);
  return (P - P.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale &&
         eig.eigenvalues().minCoeff() >= -1e-12 * scale;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mocomp;
  double minutes = 60.0;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--minutes") == 0) minutes = std::atof(argv[i + 1]);
  }
  const double duration_s = 60.0 * minutes, early_s = std::min(600.0, duration_s / 6.0);
  const auto wall0 = std::chrono::steady_clock::now();

  // The closed loop: partial occlusions every minute (two markers for 5 s, one for 3 s), no
  // blackout, so that any hold is one the scenario did not call for.
  sim::MotionCompensationOptions o;
  sim::MotionCompensationScenario& sc = o.scenario;
  sc.duration_s = duration_s;
  sc.target.phases.clear();
  for (double t = 20.0; t + 30.0 < duration_s; t += 60.0) {
    sc.target.phases.push_back({t, t + 5.0, {0, 1}});
    sc.target.phases.push_back({t + 20.0, t + 23.0, {2}});
  }
  o.log_rate_hz = 1.0;  // the log is the output, not what is soaked
  double rss_early = 0.0, rss_end = 0.0;
  o.each_second = [&](double t) {
    if (t - sc.settle_s >= early_s && rss_early == 0.0) rss_early = RssMiB();
    rss_end = RssMiB();  // the last second's
  };
  const sim::MotionCompensationRun run =
      sim::RunMotionCompensation(o, CompensationMode::kPredictive);
  const sim::MotionCompensationSummary& s = run.summary;
  const double wall_loop =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("closed loop, %.0f min of hand-held motion with occlusions (predictive):\n", minutes);
  std::printf("  RSS at %.1f min %.1f MiB, at %.1f min %.1f MiB; covariance SPD throughout: %s\n",
              early_s / 60.0, rss_early, minutes, rss_end, s.covariance_ok ? "yes" : "NO");
  std::printf(
      "  holds %lld (%.2f s held), tool error RMS %.3f mm, max %.3f mm; %.0f s of wall time\n",
      static_cast<long long>(s.holds), s.hold_time_s, s.tool_error_mm.rms, s.tool_error_mm.max,
      wall_loop);
  for (size_t k = 0; k < s.hold_reasons.size(); ++k) {
    const double t = s.hold_reason_times_s[k];
    const char* phase = "no occlusion phase";
    for (const sim::OcclusionPhase& p : sc.target.phases) {
      if (t >= p.start_s && t < p.end_s + 0.5)
        phase = p.visible.size() == 1 ? "one marker left" : "two markers left";
    }
    std::printf("    hold at %.2f s (%s): %s\n", t, phase, s.hold_reasons[k].c_str());
  }

  // The EKF on a session of the same length, sample by sample.
  sim::TrackingScenario tsc = sim::TrackingScenario::Default();
  tsc.duration_s = duration_s;
  tsc.phases.clear();
  const TrackingSession session = sim::SimulateTrackingSession(tsc);
  const double rss_session = RssMiB();
  OtsImuEkf ekf(session.filter);
  bool spd = true;
  double ekf_early = 0.0, next_check = 1.0;
  size_t j = 0;
  const auto wall1 = std::chrono::steady_clock::now();
  for (const ImuSample& imu : session.imu) {
    while (j < session.ots.size() && session.ots[j].t_rx_s < imu.t_s)
      ekf.AddOtsFrame(session.ots[j++]);
    ekf.AddImu(imu);
    if (imu.t_s >= next_check && ekf.initialised()) {
      spd = spd && CovarianceOk(ekf.covariance());
      next_check += 1.0;
      if (imu.t_s >= early_s && ekf_early == 0.0) ekf_early = RssMiB();
    }
  }
  const double ekf_end = RssMiB();
  const double wall_ekf =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall1).count();
  const OtsImuEkfCounters& c = ekf.counters();
  std::printf("EKF, %.0f min session (%zu IMU samples, %zu frames, held in memory: %.1f MiB):\n",
              minutes, session.imu.size(), session.ots.size(), rss_session);
  std::printf("  RSS at %.1f min %.1f MiB, at %.1f min %.1f MiB; covariance SPD throughout: %s\n",
              early_s / 60.0, ekf_early, minutes, ekf_end, spd ? "yes" : "NO");
  std::printf("  frames fused %lld, markers gated %lld, restarts %lld; %.1f s of wall time\n",
              static_cast<long long>(c.frames_fused), static_cast<long long>(c.markers_gated),
              static_cast<long long>(c.reacquisitions), wall_ekf);
  std::printf("peak RSS of the process: %.1f MiB\n", PeakRssMiB());
  return s.covariance_ok && spd ? 0 : 1;
}
