#include "mocomp/calib/time_offset_calibration.h"

#include "golden_section.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::calib {

bool TimeOffsetOptions::IsValid(std::string* why) const {
  const bool ok = search_s > 0.0 && grid_hz > 0.0 && speed_window_s > 0.0 &&
                  pair_spacing_s >= 0.0 && refine_window_s > 0.0 && tolerance_s > 0.0 &&
                  windows >= 0 && bootstrap_replicates >= 0 &&
                  (bootstrap_replicates == 0 || windows >= 2) && sigma_m > 0.0 && sigma_rad > 0.0 &&
                  solver.IsValid(why);
  if (!ok && why && why->empty())
    *why =
        "search, grid, window, tolerance and sigmas must be positive, the spacing, windows and "
        "bootstrap replicates >= 0, and the bootstrap needs 2 or more windows";
  return ok;
}

namespace {

// The sample standard deviation (n - 1).
double StandardDeviation(const std::vector<double>& x) {
  double mean = 0.0, ss = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

// The offset search compares the costs of nearby problems: one scale for all of them.
PosePairOptions AtFixedScale(PosePairOptions o) {
  o.scale_from_data = false;
  return o;
}

void CheckStream(const std::vector<StampedPose>& s, const char* name) {
  MOCOMP_THROW_UNLESS(s.size() >= 10, "time offset: stream " << name << " has " << s.size()
                                                             << " poses, 10 or more needed");
  for (size_t i = 1; i < s.size(); ++i) {
    MOCOMP_THROW_UNLESS(s[i].t_s > s[i - 1].t_s, "time offset: stream "
                                                     << name << ": time " << s[i].t_s << " s (pose "
                                                     << i << ") does not increase");
    MOCOMP_THROW_UNLESS(s[i].T.matrix().allFinite(),
                        "time offset: stream " << name << ": pose " << i << " is not finite");
  }
}

// Angular speed (rad/s) of a stream over a window, resampled on a grid starting at t0.
std::vector<double> AngularSpeed(const std::vector<StampedPose>& s, double t0, double dt, size_t n,
                                 double window) {
  std::vector<double> w(n, std::nan(""));  // NaN where the window leaves the stream
  for (size_t k = 0; k < n; ++k) {
    const double t = t0 + dt * static_cast<double>(k);
    Pose a, b;
    if (TruthAt(s, t - 0.5 * window, &a) && TruthAt(s, t + 0.5 * window, &b)) {
      w[k] = LogSo3(a.linear().transpose() * b.linear()).norm() / window;
    }
  }
  return w;
}

// The pose pairs A_i, B(t_i + offset) along A, pair_spacing_s apart within each run of
// increasing times.
PosePairProblem Pairs(const std::vector<StampedPose>& A, const std::vector<StampedPose>& B,
                      double offset, const TimeOffsetOptions& o) {
  PosePairProblem p;
  p.sigma_m = o.sigma_m;
  p.sigma_rad = o.sigma_rad;
  double next = -1e300, previous = -1e300;
  for (const StampedPose& a : A) {
    if (a.t_s < previous) next = -1e300;  // a new run of samples (a bootstrap's blocks)
    previous = a.t_s;
    if (a.t_s < next) continue;
    Pose b;
    if (!TruthAt(B, a.t_s + offset, &b)) continue;
    p.A.push_back(a.T);
    p.B.push_back(b);
    next = a.t_s + o.pair_spacing_s;
  }
  return p;
}

// The whitened AX = ZB cost at an offset, over the pairs of the samples A_used (the same ones at
// every offset, so that the costs compare).
struct Profile {
  const std::vector<StampedPose>& B;
  const TimeOffsetOptions& o;
  std::vector<StampedPose> A_used;

  double Cost(double offset, PosePairSummary* out = nullptr) const {
    PosePairProblem p = Pairs(A_used, B, offset, o);
    PosePairOptions search = AtFixedScale(o.solver);
    search.covariance = out != nullptr;  // the search compares costs only
    const PosePairSummary s = SolveAxZb(p, search);
    double c = 0.0;
    for (size_t i = 0; i < s.pair_translation_m.size(); ++i) {
      const double et = s.pair_translation_m[i] / o.sigma_m,
                   er = s.pair_rotation_rad[i] / o.sigma_rad;
      c += 0.5 * (et * et + er * er);
    }
    if (out) *out = s;
    return c;
  }
};

}  // namespace

TimeOffsetSummary SolveAxZbWithTimeOffset(const std::vector<StampedPose>& A,
                                          const std::vector<StampedPose>& B,
                                          const TimeOffsetOptions& o) {
  ThrowUnlessValid(o, "TimeOffsetOptions");
  CheckStream(A, "A");
  CheckStream(B, "B");
  const double t0 = std::max(A.front().t_s, B.front().t_s),
               t1 = std::min(A.back().t_s, B.back().t_s);
  MOCOMP_THROW_UNLESS(t1 - t0 > 4.0 * o.search_s, "time offset: the streams overlap for "
                                                      << std::max(0.0, t1 - t0)
                                                      << " s, more than 4 x search_s needed");
  TimeOffsetSummary r;

  // 1. Correlation of the angular speeds: w_A(t) against w_B(t + offset).
  const double dt = 1.0 / o.grid_hz;
  const size_t n = static_cast<size_t>((t1 - t0) / dt);
  const std::vector<double> wa = AngularSpeed(A, t0, dt, n, o.speed_window_s),
                            wb = AngularSpeed(B, t0, dt, n, o.speed_window_s);
  const int max_lag = static_cast<int>(std::lround(o.search_s / dt));
  // The speeds are the same function of time up to the offset (no scale: both streams see the
  // same rigid rotation), so the offset minimises their mean squared difference; the
  // correlation coefficient there says how well they agree.
  struct Match {
    double msd = 1e300, ncc = -1.0;
  };
  auto match = [&](int lag) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, sd = 0;
    int m = 0;
    for (size_t k = 0; k < n; ++k) {
      const long j = static_cast<long>(k) + lag;
      if (j < 0 || j >= static_cast<long>(n)) continue;
      const double x = wa[k], y = wb[static_cast<size_t>(j)];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      sa += x;
      sb += y;
      saa += x * x;
      sbb += y * y;
      sab += x * y;
      sd += (x - y) * (x - y);
      ++m;
    }
    Match out;
    if (m < 10) return out;
    out.msd = sd / m;
    const double cov = sab - sa * sb / m, va = saa - sa * sa / m, vb = sbb - sb * sb / m;
    out.ncc = va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : -1.0;
    return out;
  };
  int best = 0;
  Match best_m;
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    const Match mt = match(lag);
    if (mt.msd < best_m.msd) {
      best_m = mt;
      best = lag;
    }
  }
  // Sub-sample minimum by a parabola through the neighbours.
  const double cm = match(best - 1).msd, cp = match(best + 1).msd, best_c = best_m.ncc;
  const double denom = cm - 2.0 * best_m.msd + cp;
  const double frac = denom > 1e-300 ? 0.5 * (cm - cp) / denom : 0.0;
  r.correlation_offset_s = (best + std::clamp(frac, -0.5, 0.5)) * dt;
  r.correlation_peak = best_c;

  // 2. The residuals' scale from a first solve at the correlation peak (per axis: the RMS of the
  // norms over sqrt(3)).
  TimeOffsetOptions scaled = o;
  {
    const PosePairSummary first =
        SolveAxZb(Pairs(A, B, r.correlation_offset_s, o), AtFixedScale(o.solver));
    if (first.rms_translation_m > 0.0 && first.rms_rotation_rad > 0.0) {
      scaled.sigma_m = first.rms_translation_m / std::sqrt(3.0);
      scaled.sigma_rad = first.rms_rotation_rad / std::sqrt(3.0);
    }
  }
  r.sigma_m = scaled.sigma_m;
  r.sigma_rad = scaled.sigma_rad;

  // 3. Refinement on the AX = ZB cost (golden section), on pairs valid over the whole window.
  Profile prof{B, scaled, {}};
  for (const StampedPose& a : A) {
    Pose tmp;
    if (TruthAt(B, a.t_s + r.correlation_offset_s - o.refine_window_s, &tmp) &&
        TruthAt(B, a.t_s + r.correlation_offset_s + o.refine_window_s, &tmp)) {
      prof.A_used.push_back(a);
    }
  }
  auto refine = [&](const Profile& pr) {
    return GoldenSectionMinimum([&pr](double x) { return pr.Cost(x); },
                                r.correlation_offset_s - o.refine_window_s,
                                r.correlation_offset_s + o.refine_window_s, o.tolerance_s);
  };
  r.offset_s = refine(prof);
  const double c0 = prof.Cost(r.offset_s, &r.calibration);
  r.num_pairs = static_cast<int>(r.calibration.pair_translation_m.size());
  // sigma from the curvature, with the residuals' own scale: chi^2 = 2 C / s^2, s^2 from the
  // cost at the minimum per degree of freedom (6 per pair, 12 for X and Z, 1 for the offset).
  const double h = 2e-3;
  const double curvature =
      ParabolaThroughThree(prof.Cost(r.offset_s - h), c0, prof.Cost(r.offset_s + h), h).curvature;
  const double dof = 6.0 * r.num_pairs - 13.0;
  const double s2 = dof > 0 ? 2.0 * c0 / dof : 1.0;
  r.sigma_offset_s = curvature > 0 ? std::sqrt(s2 / curvature) : std::nan("");
  r.without_offset = SolveAxZb(Pairs(A, B, 0.0, scaled), AtFixedScale(scaled.solver));

  // 4. The sigma over time windows: the same refinement on each window's pairs alone.
  const size_t k_windows = static_cast<size_t>(o.windows);
  if (k_windows >= 2 && prof.A_used.size() >= 10 * k_windows) {
    for (size_t w = 0; w < k_windows; ++w) {
      const size_t a = w * prof.A_used.size() / k_windows,
                   b = (w + 1) * prof.A_used.size() / k_windows;
      r.window_offsets_s.push_back(
          refine(Profile{B, scaled, {prof.A_used.begin() + a, prof.A_used.begin() + b}}));
    }
    r.sigma_offset_windows_s = StandardDeviation(r.window_offsets_s) / std::sqrt(k_windows);
    // 5. The block bootstrap: the same windows, drawn with replacement.
    std::mt19937_64 rng(o.bootstrap_seed);
    std::uniform_int_distribution<size_t> pick(0, k_windows - 1);
    for (int b = 0; b < o.bootstrap_replicates; ++b) {
      Profile rep{B, scaled, {}};
      for (size_t w = 0; w < k_windows; ++w) {
        const size_t k = pick(rng);
        rep.A_used.insert(rep.A_used.end(),
                          prof.A_used.begin() + k * prof.A_used.size() / k_windows,
                          prof.A_used.begin() + (k + 1) * prof.A_used.size() / k_windows);
      }
      r.bootstrap_offsets_s.push_back(refine(rep));
    }
    if (r.bootstrap_offsets_s.size() >= 2) {
      r.sigma_offset_bootstrap_s = StandardDeviation(r.bootstrap_offsets_s);
    }
  }
  return r;
}

}  // namespace mocomp::calib
