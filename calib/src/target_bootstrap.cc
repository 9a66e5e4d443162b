#include "target_bootstrap.h"

#include "golden_section.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include <Eigen/Cholesky>

#include "mocomp/core/random_vector.h"

namespace mocomp::calib::internal {
namespace {

// One replicate's outputs minus the solution's (outputs, W_g, latency); false if it failed.
bool Replicate(const TrackingSession& s, const TargetCalibrationOptions& o,
               const std::vector<Frame>& frames, const TargetSolution& sol, double h,
               const Eigen::VectorXd& outputs0, int b, Eigen::VectorXd* d) {
  std::seed_seq seq{static_cast<uint64_t>(o.bootstrap_seed), static_cast<uint64_t>(b)};
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> n(0.0, 1.0);
  // The problem reads only the setup and the IMU samples of a session; the frames come apart.
  TrackingSession sb;
  sb.filter = s.filter;
  sb.imu = s.imu;
  const double sqrt_rate = std::sqrt(s.filter.imu.rate_hz);
  for (ImuSample& m : sb.imu) {
    m.U_w += s.filter.imu.gyro_noise_density * sqrt_rate * DrawVector<3>(n, rng);
    m.U_a += s.filter.imu.accel_noise_density * sqrt_rate * DrawVector<3>(n, rng);
  }
  const MarkerNoiseModel noise(s.filter.ots.noise_lateral_m, s.filter.ots.noise_along_m,
                               s.filter.ots.W_cameras);
  std::vector<Frame> fb = frames;
  for (Frame& f : fb) {
    for (MarkerObservation& m : f.markers) {
      const Eigen::Matrix3d L = noise.Covariance(m.W_p).llt().matrixL();
      m.W_p += L * DrawVector<3>(n, rng);
    }
  }
  CalibrationProblem problem(sb, o, std::move(fb), sol.states, sol.latency_s);
  Params p, tmp;
  TargetCalibrationSummary check;
  const double c0 = problem.Solve(sol.latency_s, sol.params, &p, nullptr, false, &check);
  if (!check.converged) return false;
  const bool known = !o.estimate_geometry;
  const int dim = static_cast<int>(outputs0.size());
  d->resize(dim + 4);
  d->head(dim) = Outputs(p, s, known, sol.R_ref) - outputs0;
  for (int k = 0; k < 3; ++k) (*d)[dim + k] = p.W_g[k] - sol.params.W_g[k];
  (*d)[dim + 3] = 0.0;
  if (o.estimate_latency) {
    const double cp = problem.Solve(sol.latency_s + h, p, &tmp, nullptr, false, nullptr);
    const double cm = problem.Solve(sol.latency_s - h, p, &tmp, nullptr, false, nullptr);
    const Parabola parabola = ParabolaThroughThree(cm, c0, cp, h);
    if (!(parabola.curvature > 0.0)) return false;
    (*d)[dim + 3] = parabola.vertex_step;
  }
  return d->allFinite();
}

}  // namespace

TargetSpread BootstrapTarget(const TrackingSession& s, const TargetCalibrationOptions& o,
                             const std::vector<Frame>& frames, const TargetSolution& sol,
                             double h) {
  const Eigen::VectorXd outputs0 = Outputs(sol.params, s, !o.estimate_geometry, sol.R_ref);
  const int B = o.bootstrap_replicates;
  std::vector<Eigen::VectorXd> d(static_cast<size_t>(B));
  std::vector<char> ok(static_cast<size_t>(B), 0);
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int b = next++; b < B; b = next++) {
      try {
        ok[b] = Replicate(s, o, frames, sol, h, outputs0, b, &d[b]);
      } catch (const std::exception&) {
        ok[b] = 0;  // a replicate that fails is left out, as one that does not converge
      }
    }
  };
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, B);
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  TargetSpread spread;
  Eigen::VectorXd sq = Eigen::VectorXd::Zero(outputs0.size() + 4);
  for (int b = 0; b < B; ++b) {
    if (!ok[b]) continue;
    sq += d[b].cwiseAbs2();
    ++spread.replicates;
  }
  if (spread.replicates < 2) return spread;
  const Eigen::VectorXd sigma = (sq / spread.replicates).cwiseSqrt();
  spread.sigma_outputs = sigma.head(outputs0.size());
  spread.sigma_W_g = sigma.segment<3>(outputs0.size());
  if (o.estimate_latency) spread.sigma_latency_s = sigma[sigma.size() - 1];
  return spread;
}

}  // namespace mocomp::calib::internal
