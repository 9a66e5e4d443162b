#include "mocomp/offline/tracking_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mocomp/core/check.h"
#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/se3.h"

namespace mocomp {
namespace {

// The standard normal quantile (Acklam's rational approximation, |error| < 1.2e-9).
double NormalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double lo = 0.02425;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - lo) return -NormalQuantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// One sample's errors: position (m, in W, and its part along the line of sight, NaN without
// cameras) and orientation (rad).
struct SampleError {
  double position_m, along_m, rotation_rad;
};

struct Accumulator {
  PoseErrorStats s;
  double sum_m2 = 0.0, sum_rad2 = 0.0, sum_along2 = 0.0;
  void Add(const SampleError& e) {
    ++s.n;
    sum_m2 += e.position_m * e.position_m;
    sum_rad2 += e.rotation_rad * e.rotation_rad;
    sum_along2 += e.along_m * e.along_m;
    s.max_m = std::max(s.max_m, e.position_m);
    s.max_rad = std::max(s.max_rad, e.rotation_rad);
  }
  PoseErrorStats Get() const {
    PoseErrorStats r = s;
    if (s.n) {
      r.rms_m = std::sqrt(sum_m2 / s.n);
      r.rms_rad = std::sqrt(sum_rad2 / s.n);
      if (std::isfinite(sum_along2)) {  // NaN without cameras
        r.rms_along_m = std::sqrt(sum_along2 / s.n);
        r.rms_across_m = std::sqrt(std::max(0.0, sum_m2 - sum_along2) / (2.0 * s.n));
      }
    }
    return r;
  }
};

int UsableMarkers(const OtsFrame& f, const OtsImuEkfOptions& o) {
  int n = 0;
  for (int k = 0; k < f.num_markers; ++k) {
    const MarkerObservation& m = f.markers[k];
    if (m.W_p.allFinite() && m.quality >= o.ots.quality_min && m.marker >= 0 &&
        m.marker < static_cast<int>(o.target.markers.size())) {
      ++n;
    }
  }
  return n;
}

}  // namespace

double ChiSquareQuantile(double p, int dof) {
  MOCOMP_THROW_UNLESS(p > 0.0 && p < 1.0 && dof >= 1, "ChiSquareQuantile: 0 < p < 1, dof >= 1");
  const double k = dof;
  const double z = NormalQuantile(p);
  const double h = 2.0 / (9.0 * k);
  const double c = 1.0 - h + z * std::sqrt(h);
  return k * std::max(0.0, c * c * c);
}

TrackingEvaluation EvaluateTracking(const TrackingSession& session, const TrackingEstimate& est,
                                    const TrackingEvaluationOptions& opt) {
  MOCOMP_THROW_UNLESS(!session.truth_W_T_O.empty(), "evaluation needs the session's truth");
  MOCOMP_THROW_UNLESS(!est.t_s.empty(), "the estimate is empty");
  const OtsImuEkfOptions& fo = session.filter;
  TrackingEvaluation ev;

  // Visible markers over time, as the estimator knows them: each frame's count holds from the
  // time it is received.
  std::vector<std::pair<double, int>> seen;
  for (const OtsFrame& f : session.ots) seen.push_back({f.t_rx_s, UsableMarkers(f, fo)});
  std::sort(seen.begin(), seen.end());
  // Strictly before t: a frame received at t is fused after the IMU sample of that time. A
  // session file has no rows for a frame without markers, so a gap of more than 1.5 frame
  // periods counts as a blackout too.
  const double gap_s = 1.5 / session.filter.ots.rate_hz;
  auto visible_at = [&](double t) {
    auto it = std::lower_bound(seen.begin(), seen.end(), std::make_pair(t, -1));
    if (it == seen.begin() || t - (it - 1)->first > gap_s) return 0;
    return (it - 1)->second;
  };

  // The error's component along the line of sight from the cameras' centre to the truth.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d W_camera_center = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : fo.ots.W_cameras)
    W_camera_center += c / static_cast<double>(fo.ots.W_cameras.size());
  auto along = [&](const Eigen::Vector3d& W_p_true, const Eigen::Vector3d& W_p_est) {
    const Eigen::Vector3d u = W_p_true - W_camera_center;
    if (fo.ots.W_cameras.empty() || !(u.norm() > 1e-9)) return nan;
    return u.normalized().dot(W_p_est - W_p_true);
  };

  Accumulator all, three, onetwo, one, two, black, after;
  double worst_ratio = 0.0;
  bool any_cov = !est.P_pose.empty();
  int64_t nees_in = 0, nees_n = 0;
  double nees_sum = 0.0;
  const double nees_lo = ChiSquareQuantile(0.025, 6), nees_hi = ChiSquareQuantile(0.975, 6);
  double blackout_end = -1.0, recovery = 0.0;
  bool in_blackout = false, recovering = false;
  for (size_t k = 0; k < est.t_s.size(); ++k) {
    const double t = est.t_s[k];
    Pose truth;
    if (t < opt.startup_s || !TruthAt(session.truth_W_T_O, t, &truth, opt.truth_max_gap_s))
      continue;
    const PoseDistance d = Distance(truth, est.W_T_O[k]);
    const SampleError err{d.translation_m, along(truth.translation(), est.W_T_O[k].translation()),
                          d.rotation_rad};
    const int n = visible_at(t);
    if (n == 0) {
      black.Add(err);
      in_blackout = true;
    } else {
      if (in_blackout) {
        blackout_end = t;
        in_blackout = false;
        recovering = true;
      }
      all.Add(err);
      if (blackout_end >= 0.0 && t - blackout_end < opt.recovery_window_s) {
        after.Add(err);
      } else {
        if (n >= 3) {
          three.Add(err);
        } else {
          onetwo.Add(err);
          (n == 1 ? one : two).Add(err);
        }
      }
      if (recovering && d.translation_m < opt.recovery_threshold_m) {
        recovery = std::max(recovery, t - blackout_end);
        recovering = false;
      }
    }
    if (any_cov && est.P_pose[k].allFinite()) {
      const Pose W_T_U_true = truth * fo.O_T_U;
      const Pose W_T_U_est = est.W_T_O[k] * fo.O_T_U;
      Vector6d e;
      e.head<3>() = W_T_U_true.translation() - W_T_U_est.translation();
      e.tail<3>() = LogSo3(W_T_U_est.linear().transpose() * W_T_U_true.linear());
      const Matrix6d& P = est.P_pose[k];
      const double nees = e.dot(P.ldlt().solve(e));
      nees_sum += nees;
      ++nees_n;
      if (nees >= nees_lo && nees <= nees_hi) ++nees_in;
      if (n == 0) {
        for (int a = 0; a < 3; ++a) {
          worst_ratio = std::max(worst_ratio, std::abs(e[a]) / (3.0 * std::sqrt(P(a, a))));
        }
      }
    }
  }
  if (recovering) recovery = std::numeric_limits<double>::quiet_NaN();  // never back below
  ev.outside_blackout = all.Get();
  ev.three_plus = three.Get();
  ev.one_two = onetwo.Get();
  ev.one = one.Get();
  ev.two = two.Get();
  ev.blackout = black.Get();
  ev.after_blackout = after.Get();
  ev.recovery_s = recovery;
  ev.blackout_sigma_ratio = (any_cov && black.s.n) ? worst_ratio : nan;
  ev.nees_in_bounds = nees_n ? static_cast<double>(nees_in) / nees_n : nan;
  ev.nees_mean = nees_n ? nees_sum / nees_n : nan;

  int64_t nis_in = 0;
  double nis_per_dof = 0.0;
  for (const NisSample& s : est.nis) {
    if (s.dof <= 0) continue;
    nis_per_dof += s.nis / s.dof;
    if (s.nis >= ChiSquareQuantile(0.025, s.dof) && s.nis <= ChiSquareQuantile(0.975, s.dof))
      ++nis_in;
  }
  ev.nis_in_bounds = est.nis.empty() ? nan : static_cast<double>(nis_in) / est.nis.size();
  ev.nis_mean_per_dof = est.nis.empty() ? nan : nis_per_dof / est.nis.size();

  // The lag: the shift of the estimate's time stamps that minimises the position RMS.
  double best = std::numeric_limits<double>::infinity();
  for (int ms = -100; ms <= 100; ++ms) {
    double sum = 0.0;
    int64_t n = 0;
    for (size_t k = 0; k < est.t_s.size(); k += 10) {
      Pose truth;
      const double t = est.t_s[k] - 1e-3 * ms;
      if (est.t_s[k] < opt.startup_s || visible_at(est.t_s[k]) < 3 ||
          !TruthAt(session.truth_W_T_O, t, &truth, opt.truth_max_gap_s)) {
        continue;
      }
      sum += (truth.translation() - est.W_T_O[k].translation()).squaredNorm();
      ++n;
    }
    if (n && sum / n < best) {
      best = sum / n;
      ev.lag_s = 1e-3 * ms;
    }
  }
  return ev;
}

bool HiddenMarkerOptions::IsValid(std::string* why) const {
  const bool ok = hide_every >= 1 && drop_every >= 0 && startup_s >= 0.0;
  if (!ok && why) *why = "hide_every must be >= 1, drop_every >= 0, startup_s >= 0";
  return ok;
}

HiddenMarkerScore ScoreByHiddenMarkers(const TrackingSession& session, TrackingMode mode,
                                       const HiddenMarkerOptions& o) {
  ThrowUnlessValid(o, "HiddenMarkerOptions");
  struct Hidden {
    double t_s;
    int marker;
    Eigen::Vector3d W_p;
    bool dropped;
  };
  std::vector<Hidden> hidden;
  TrackingSession s = session;
  int turn = 0;
  for (size_t i = 0; i < s.ots.size(); ++i) {
    OtsFrame& f = s.ots[i];
    const double t = s.filter.ots.CaptureTime(f.t_rx_s);
    const int M = static_cast<int>(s.filter.target.markers.size());
    if (o.drop_every > 0 && i % static_cast<size_t>(o.drop_every) == 2) {
      for (int k = 0; k < f.num_markers; ++k) {
        if (IsUsableMarker(f.markers[k], M, s.filter.ots.quality_min)) {
          hidden.push_back({t, f.markers[k].marker, f.markers[k].W_p, true});
        }
      }
      f.num_markers = 0;
      continue;
    }
    if (i % static_cast<size_t>(o.hide_every) != 0 || f.num_markers < 2) continue;
    const int k = turn++ % f.num_markers;
    if (IsUsableMarker(f.markers[k], M, s.filter.ots.quality_min)) {
      hidden.push_back({t, f.markers[k].marker, f.markers[k].W_p, false});
    }
    for (int j = k; j + 1 < f.num_markers; ++j) f.markers[j] = f.markers[j + 1];
    --f.num_markers;
  }
  const TrackingEstimate est = ReplayTracking(s, mode);
  MOCOMP_THROW_UNLESS(!est.t_s.empty(), "hidden-marker score: the estimator never started");
  std::vector<StampedPose> trajectory;
  for (size_t k = 0; k < est.t_s.size(); ++k) trajectory.push_back({est.t_s[k], est.W_T_O[k]});
  HiddenMarkerScore r;
  double sh = 0.0, sd = 0.0;
  for (const Hidden& h : hidden) {
    Pose W_T_O;
    if (h.t_s < est.t_s.front() + o.startup_s || !TruthAt(trajectory, h.t_s, &W_T_O)) continue;
    const double e = (W_T_O * s.filter.target.markers[h.marker] - h.W_p).norm();
    if (h.dropped) {
      sd += e * e;
      r.dropped_max_m = std::max(r.dropped_max_m, e);
      ++r.dropped_n;
    } else {
      sh += e * e;
      r.hidden_max_m = std::max(r.hidden_max_m, e);
      ++r.hidden_n;
    }
  }
  MOCOMP_THROW_UNLESS(r.hidden_n + r.dropped_n > 0,
                      "hidden-marker score: no marker could be scored");
  r.hidden_rms_m = r.hidden_n ? std::sqrt(sh / r.hidden_n) : std::nan("");
  r.dropped_rms_m = r.dropped_n ? std::sqrt(sd / r.dropped_n) : std::nan("");
  return r;
}

}  // namespace mocomp
