#include "mocomp/offline/occlusion_test.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/offline/tracking_evaluation.h"

namespace mocomp {

bool OcclusionTestOptions::IsValid(std::string* why) const {
  if (!(window_s > 0.0 && period_s > window_s && startup_s >= 0.0)) {
    if (why) *why = "0 < window_s < period_s and startup_s >= 0 expected";
    return false;
  }
  return true;
}

namespace {

struct Hidden {
  int window;
  double t_s;
  int marker;
  Eigen::Vector3d W_p;
  Pose W_T_O_held;
};

// Accumulates squared errors and maxima.
struct Errors {
  int64_t n = 0;
  double sum2 = 0.0, max = 0.0, hold_sum2 = 0.0, hold_max = 0.0;
  void Add(double e, double hold) {
    ++n;
    sum2 += e * e;
    max = std::max(max, e);
    hold_sum2 += hold * hold;
    hold_max = std::max(hold_max, hold);
  }
};

}  // namespace

OcclusionTestScore ScoreByOcclusionWindows(const TrackingSession& session, TrackingMode mode,
                                           const OcclusionTestOptions& o) {
  ThrowUnlessValid(o, "OcclusionTestOptions");
  MOCOMP_THROW_UNLESS(!session.ots.empty() && !session.imu.empty(),
                      "occlusion test: the session has no frames or no IMU samples");
  const OtsImuEkfOptions& filter = session.filter;
  const int M = static_cast<int>(filter.target.markers.size());
  const double t0 = session.imu.front().t_s + o.startup_s;
  const double t_end = session.imu.back().t_s;
  std::vector<std::pair<double, double>> windows;
  std::vector<Errors> per;
  Errors all;
  // One replay per phase: windows at t0 + phase + k period, so that over the phases every
  // second of the period starts one window.
  for (double phase = 0.0; phase + 1e-9 < o.period_s; phase += 1.0) {
    std::vector<std::pair<double, double>> these;
    for (double start = t0 + phase; start + o.window_s <= t_end; start += o.period_s) {
      these.emplace_back(start, start + o.window_s);
    }
    if (these.empty()) continue;
    TrackingSession s = session;
    std::vector<Hidden> hidden;
    Pose last_fit = Pose::Identity();
    bool have_fit = false;
    size_t w = 0;
    for (OtsFrame& f : s.ots) {
      const double t = filter.ots.CaptureTime(f.t_rx_s);
      while (w < these.size() && t >= these[w].second) ++w;
      if (!(w < these.size() && t >= these[w].first)) {
        const PointSetFitResult fit =
            FitPointSet(filter.target, f.markers.data(), f.num_markers, filter.ots.quality_min);
        if (fit.ok) {
          last_fit = fit.W_T_body;
          have_fit = true;
        }
        continue;
      }
      int kept = 0;
      bool keep_one = o.kind == OcclusionTestOptions::Kind::kSingleMarker;
      for (int k = 0; k < f.num_markers; ++k) {
        const MarkerObservation& m = f.markers[k];
        const bool usable = IsUsableMarker(m, M, filter.ots.quality_min);
        if (usable && keep_one) {
          f.markers[kept++] = m;
          keep_one = false;
          continue;
        }
        if (usable && have_fit) {
          hidden.push_back({static_cast<int>(windows.size() + w), t, m.marker, m.W_p, last_fit});
        }
      }
      f.num_markers = kept;
    }
    const TrackingEstimate est = ReplayTracking(s, mode);
    MOCOMP_THROW_UNLESS(!est.t_s.empty(), "occlusion test: the estimator never started");
    std::vector<StampedPose> trajectory;
    trajectory.reserve(est.t_s.size());
    for (size_t k = 0; k < est.t_s.size(); ++k) trajectory.push_back({est.t_s[k], est.W_T_O[k]});
    windows.insert(windows.end(), these.begin(), these.end());
    per.resize(windows.size());
    for (const Hidden& h : hidden) {
      Pose W_T_O;
      if (!TruthAt(trajectory, h.t_s, &W_T_O)) continue;
      const Eigen::Vector3d& O_p = filter.target.markers[h.marker];
      const double e = (W_T_O * O_p - h.W_p).norm();
      const double hold = (h.W_T_O_held * O_p - h.W_p).norm();
      per[h.window].Add(e, hold);
      all.Add(e, hold);
    }
  }
  MOCOMP_THROW_UNLESS(!windows.empty(), "occlusion test: the session is shorter than one window");
  MOCOMP_THROW_UNLESS(all.n > 0, "occlusion test: no hidden marker could be scored");
  OcclusionTestScore r;
  std::vector<size_t> order(windows.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&windows](size_t a, size_t b) { return windows[a].first < windows[b].first; });
  for (size_t k : order) {
    const Errors& e = per[k];
    if (e.n == 0) continue;
    r.windows.push_back({windows[k].first, windows[k].second, e.n, std::sqrt(e.sum2 / e.n), e.max,
                         std::sqrt(e.hold_sum2 / e.n), e.hold_max});
  }
  r.n = all.n;
  r.rms_m = std::sqrt(all.sum2 / all.n);
  r.max_m = all.max;
  r.hold_rms_m = std::sqrt(all.hold_sum2 / all.n);
  r.hold_max_m = all.hold_max;
  return r;
}

}  // namespace mocomp
