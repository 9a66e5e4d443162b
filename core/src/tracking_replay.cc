#include "mocomp/core/tracking_replay.h"

#include "mocomp/core/check.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp {

TrackingMode ParseTrackingMode(const std::string& name) {
  if (name == "tight") return TrackingMode::kTight;
  if (name == "loose") return TrackingMode::kLoose;
  if (name == "ots-only") return TrackingMode::kOtsOnly;
  throw std::invalid_argument("unknown tracking mode '" + name + "' (tight, loose, ots-only)");
}

const char* TrackingModeName(TrackingMode mode) {
  switch (mode) {
    case TrackingMode::kTight: return "tight";
    case TrackingMode::kLoose: return "loose";
    case TrackingMode::kOtsOnly: return "ots-only";
  }
  return "?";
}

namespace {

// The loosely coupled measurement: the fitted pose, handed to the filter as the model's markers
// at that pose. Frames with fewer than 3 markers give nothing.
bool LooseFrame(const OtsFrame& in, const OtsImuEkfOptions& o, OtsFrame* out) {
  const PointSetFitResult fit =
      FitPointSet(o.target, in.markers.data(), in.num_markers, o.quality_min);
  *out = OtsFrame();
  out->t_rx_s = in.t_rx_s;
  if (!fit.ok) return false;
  for (size_t j = 0; j < o.target.markers.size(); ++j) {
    out->Add({static_cast<int>(j), fit.W_T_body * o.target.markers[j], 1.0});
  }
  return true;
}

}  // namespace

TrackingEstimate ReplayTracking(const TrackingSession& session, TrackingMode mode) {
  TrackingEstimate est;
  est.mode = mode;
  const OtsImuEkfOptions& options = session.filter;
  OtsImuEkf ekf(options);
  const size_t n = session.imu.size();
  est.t_s.reserve(n);
  est.W_T_O.reserve(n);
  if (mode != TrackingMode::kOtsOnly) {
    est.W_v_U.reserve(n);
    est.U_b_a.reserve(n);
    est.U_b_w.reserve(n);
    est.P_pose.reserve(n);
    est.nis.reserve(session.ots.size());
  }
  bool have_ots_pose = false;
  Pose ots_pose = Pose::Identity();
  size_t i = 0, j = 0;
  int64_t last_fused = 0;
  while (i < session.imu.size() || j < session.ots.size()) {
    const bool take_imu =
        j >= session.ots.size() || (i < session.imu.size() && session.imu[i].t_s <= session.ots[j].t_rx_s);
    if (!take_imu) {
      const OtsFrame& f = session.ots[j++];
      if (mode == TrackingMode::kOtsOnly) {
        const PointSetFitResult fit =
            FitPointSet(options.target, f.markers.data(), f.num_markers, options.quality_min);
        if (fit.ok) {
          ots_pose = fit.W_T_body;
          have_ots_pose = true;
        }
      } else if (mode == TrackingMode::kLoose) {
        OtsFrame loose;
        if (LooseFrame(f, options, &loose)) ekf.AddOtsFrame(loose);
      } else {
        ekf.AddOtsFrame(f);
      }
      continue;
    }
    const ImuSample& s = session.imu[i++];
    if (mode == TrackingMode::kOtsOnly) {
      if (!have_ots_pose) continue;
      est.t_s.push_back(s.t_s);
      est.W_T_O.push_back(ots_pose);
      continue;
    }
    if (!ekf.AddImu(s) || !ekf.initialised()) continue;
    est.t_s.push_back(ekf.time_s());
    est.W_T_O.push_back(ekf.W_T_O());
    const EkfState& x = ekf.state();
    est.W_v_U.push_back(x.W_v_U);
    est.U_b_a.push_back(x.U_b_a);
    est.U_b_w.push_back(x.U_b_w);
    est.P_pose.push_back(ekf.covariance().topLeftCorner<6, 6>());
    if (ekf.counters().frames_fused > last_fused) {
      last_fused = ekf.counters().frames_fused;
      est.nis.push_back({ekf.last_fused_time_s(), ekf.last_nis(), ekf.last_nis_dof()});
    }
  }
  est.counters = ekf.counters();
  return est;
}

}  // namespace mocomp
