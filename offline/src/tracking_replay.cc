#include "mocomp/offline/tracking_replay.h"

#include <algorithm>
#include <utility>

#include "mocomp/core/check.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp {

namespace {

// The loosely coupled measurement: the fitted pose, handed to the filter as the model's markers
// at that pose. Frames with fewer than 3 markers give nothing.
bool LooseFrame(const OtsFrame& in, const OtsImuEkfOptions& o, OtsFrame* out) {
  const PointSetFitResult fit =
      FitPointSet(o.target, in.markers.data(), in.num_markers, o.ots.quality_min);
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
  // One piece: every row.
  est.counters = ReplayTracking(session, mode, std::max<size_t>(session.imu.size(), 1),
                                [&](TrackingEstimate& piece) { est = std::move(piece); });
  return est;
}

OtsImuEkfCounters ReplayTracking(const TrackingSession& session, TrackingMode mode,
                                 size_t piece_rows,
                                 const std::function<void(TrackingEstimate& piece)>& take) {
  MOCOMP_THROW_UNLESS(piece_rows > 0, "ReplayTracking: pieces of at least one row needed");
  const OtsImuEkfOptions& options = session.filter;
  OtsImuEkf ekf(options);
  TrackingEstimate piece;
  // At a piece's first row (not after the last piece: the whole-estimate overload's piece is 0.9 GB
  // for an hour).
  const auto reserve = [&] {
    if (!piece.t_s.empty()) return;
    piece.mode = mode;
    const size_t n = std::min(piece_rows, session.imu.size());
    piece.t_s.reserve(n);
    piece.W_T_O.reserve(n);
    if (mode == TrackingMode::kOtsOnly) return;
    piece.W_v_U.reserve(n);
    piece.U_b_a.reserve(n);
    piece.U_b_w.reserve(n);
    piece.P_pose.reserve(n);
    piece.nis.reserve(std::min(piece_rows, session.ots.size()));
  };
  const auto hand_over = [&] {
    if (piece.t_s.empty()) return;
    piece.counters = ekf.counters();
    take(piece);
    piece = TrackingEstimate();
  };
  bool have_ots_pose = false;
  Pose ots_pose = Pose::Identity();
  size_t i = 0, j = 0;
  int64_t last_fused = 0;
  while (i < session.imu.size() || j < session.ots.size()) {
    const bool take_imu = j >= session.ots.size() ||
                          (i < session.imu.size() && session.imu[i].t_s <= session.ots[j].t_rx_s);
    if (!take_imu) {
      const OtsFrame& f = session.ots[j++];
      if (mode == TrackingMode::kOtsOnly) {
        const PointSetFitResult fit =
            FitPointSet(options.target, f.markers.data(), f.num_markers, options.ots.quality_min);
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
      reserve();
      piece.t_s.push_back(s.t_s);
      piece.W_T_O.push_back(ots_pose);
    } else {
      if (!ekf.AddImu(s) || !ekf.initialised()) continue;
      reserve();
      piece.t_s.push_back(ekf.time_s());
      piece.W_T_O.push_back(ekf.W_T_O());
      const EkfState& x = ekf.state();
      piece.W_v_U.push_back(x.W_v_U);
      piece.U_b_a.push_back(x.U_b_a);
      piece.U_b_w.push_back(x.U_b_w);
      piece.P_pose.push_back(ekf.covariance().topLeftCorner<6, 6>());
      if (ekf.counters().frames_fused > last_fused) {
        last_fused = ekf.counters().frames_fused;
        piece.nis.push_back({ekf.last_fused_time_s(), ekf.last_nis(), ekf.last_nis_dof()});
      }
    }
    if (piece.t_s.size() == piece_rows) hand_over();
  }
  hand_over();
  return ekf.counters();
}

EstimatePieceSource ReplayInPieces(const TrackingSession& session, TrackingMode mode) {
  return [&session, mode](size_t piece_rows,
                          const std::function<void(TrackingEstimate & piece)>& take) {
    return ReplayTracking(session, mode, piece_rows, take);
  };
}

}  // namespace mocomp
