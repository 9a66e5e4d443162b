#include "mocomp/calib/target_calibration.h"

#include "golden_section.h"
#include "target_bootstrap.h"
#include "target_calibration_problem.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "mocomp/calib/smoother_factors.h"   // PoseManifold
#include "mocomp/calib/windowed_smoother.h"  // SmoothedState
#include "mocomp/core/check.h"
#include "mocomp/core/ekf_model.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {

using internal::CalibrationProblem;
using internal::Frame;
using internal::Params;

bool TargetCalibrationOptions::IsValid(std::string* why) const {
  const bool ok = latency_search_s > 0.0 && latency_tolerance_s > 0.0 && max_iterations > 0 &&
                  (bootstrap_replicates == 0 || bootstrap_replicates >= 2);
  if (!ok && why) {
    *why =
        "latency_search_s, latency_tolerance_s and max_iterations must be positive, "
        "bootstrap_replicates 0 or at least 2";
  }
  return ok;
}

namespace {

// U_R_O from the rates: the gyro's w_U(t) = U_R_O w_O(t), w_O from the marker-body poses
// (Kabsch on the rate vectors). False without enough rotation.
bool RotationFromRates(const TrackingSession& s, double latency_s, Eigen::Matrix3d* U_R_O) {
  std::vector<std::pair<double, Pose>> poses;
  for (const OtsFrame& f : s.ots) {
    const PointSetFitResult fit =
        FitPointSet(s.filter.target, f.markers.data(), f.num_markers, s.filter.ots.quality_min);
    if (fit.ok && fit.num_used >= 3) poses.emplace_back(f.t_rx_s - latency_s, fit.W_T_body);
  }
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  int n = 0;
  size_t i = 0;
  for (size_t k = 0; k + 1 < poses.size(); ++k) {
    const double t0 = poses[k].first, t1 = poses[k + 1].first;
    if (!(t1 > t0) || t1 - t0 > 0.1) continue;
    const Eigen::Vector3d w_O =
        LogSo3(poses[k].second.linear().transpose() * poses[k + 1].second.linear()) / (t1 - t0);
    Eigen::Vector3d w_U = Eigen::Vector3d::Zero();
    int m = 0;
    while (i < s.imu.size() && s.imu[i].t_s < t0) ++i;
    for (size_t j = i; j < s.imu.size() && s.imu[j].t_s <= t1; ++j, ++m) w_U += s.imu[j].U_w;
    if (m == 0 || !w_U.allFinite()) continue;
    H += (w_U / m) * w_O.transpose();
    ++n;
  }
  if (n < 10) return false;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd;
  svd.compute(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv[2] > 1e-6 * sv[0])) return false;
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() > 0 ? 1.0 : -1.0;
  *U_R_O = svd.matrixU() * D * svd.matrixV().transpose();
  return true;
}

}  // namespace

TargetCalibrationSummary CalibrateTarget(const TrackingSession& session,
                                         const TargetCalibrationOptions& o) {
  ThrowUnlessValid(o, "TargetCalibrationOptions");
  ThrowUnlessValid(session.filter, "the session's filter setup");
  TargetCalibrationSummary sum;
  TrackingSession s = session;
  const int M = static_cast<int>(s.filter.target.markers.size());

  // The start: the rotation of O_T_U from the rates (the session's translation kept).
  if (o.rotation_from_rates) {
    Eigen::Matrix3d U_R_O;
    if (RotationFromRates(s, s.filter.ots.latency_s, &U_R_O)) {
      s.filter.O_T_U.linear() = U_R_O.transpose();
    } else {
      sum.warnings.push_back(
          "too little rotation to start O_T_U from the rates: the session's is used");
    }
  }
  // The states start from the marker fits of the frames with 3+ markers (not from a filter,
  // which a wrong setup can make diverge), velocities from their differences, biases zero.
  std::vector<Frame> frames;
  std::vector<SmoothedState> init;
  const double lat0 = s.filter.ots.latency_s;
  for (const OtsFrame& f : s.ots) {
    const double t = f.t_rx_s - lat0;
    if (t - o.latency_search_s - 0.01 < s.imu.front().t_s ||
        t + o.latency_search_s + 0.01 > s.imu.back().t_s) {
      continue;
    }
    if (!init.empty() && !(t > init.back().t_s + 1e-6)) continue;
    const PointSetFitResult fit =
        FitPointSet(s.filter.target, f.markers.data(), f.num_markers, s.filter.ots.quality_min);
    if (!fit.ok || fit.num_used < 3) continue;
    Frame fr{f.t_rx_s, {}, {}};
    for (int k = 0; k < f.num_markers; ++k) {
      if (IsUsableMarker(f.markers[k], M, s.filter.ots.quality_min))
        fr.markers.push_back(f.markers[k]);
    }
    fr.gated.assign(fr.markers.size(), false);
    frames.push_back(fr);
    SmoothedState st;
    st.t_s = t;
    SetImuPose(fit.W_T_body * s.filter.O_T_U, &st.x);
    init.push_back(st);
  }
  MOCOMP_THROW_UNLESS(init.size() >= 10,
                      "target calibration: fewer than 10 frames with 3 or more usable markers");
  for (size_t k = 0; k < init.size(); ++k) {
    const size_t a0 = k == 0 ? 0 : k - 1, a1 = std::min(k + 1, init.size() - 1);
    const double dt = init[a1].t_s - init[a0].t_s;
    if (dt > 0.0 && dt < 0.2) init[k].x.W_v_U = (init[a1].x.W_p_U - init[a0].x.W_p_U) / dt;
  }

  Params p0;
  const Pose U_T_O = Inverse(s.filter.O_T_U);
  const Eigen::Quaterniond q(U_T_O.linear());
  const double pose0[7] = {U_T_O.translation().x(),
                           U_T_O.translation().y(),
                           U_T_O.translation().z(),
                           q.x(),
                           q.y(),
                           q.z(),
                           q.w()};
  std::copy(pose0, pose0 + 7, p0.U_T_O);
  for (int k = 0; k < M; ++k) {
    const Eigen::Vector3d m = U_T_O * s.filter.target.markers[k];
    p0.U_p.push_back({m.x(), m.y(), m.z()});
  }
  if (!o.estimate_geometry) p0.U_p.clear();
  for (int k = 0; k < 3; ++k) p0.W_g[k] = s.filter.W_g[k];

  CalibrationProblem problem(s, o, frames, init, lat0);
  Params best = p0;
  double latency = lat0;
  // A first solve at the session's latency, which also gates the outliers out.
  problem.Solve(lat0, p0, &best, nullptr, false, nullptr, /*gate=*/true);
  const double h = 2e-3;  // the latency's step either side of the minimum (s)
  if (o.estimate_latency) {
    // Golden section on the cost, each solve starting from the last solution.
    auto cost = [&](double lat) {
      Params out;
      const double c = problem.Solve(lat, best, &out, nullptr, false, nullptr);
      return c;
    };
    latency = GoldenSectionMinimum(cost, lat0 - o.latency_search_s, lat0 + o.latency_search_s,
                                   o.latency_tolerance_s);
    if (latency - lat0 > 0.95 * o.latency_search_s || lat0 - latency > 0.95 * o.latency_search_s) {
      sum.warnings.push_back(
          "the latency is at the edge of its search range: widen latency_search_s");
    }
    // The first gate dropped the markers that disagree with the session's latency, which may be
    // far off: left out, they would pull every later solve back towards it. Gate again here.
    problem.ClearGate();
    const double c0 = problem.Solve(latency, best, &best, nullptr, false, nullptr, /*gate=*/true);
    // The cost near its minimum is a parabola in the latency: three solves h apart give its
    // curvature (the sigma) and its vertex, which refines the search's bracket (its tolerance
    // is of the order of the sigma itself).
    Params tmp;
    const double cp = problem.Solve(latency + h, best, &tmp, nullptr, false, nullptr);
    const double cm = problem.Solve(latency - h, best, &tmp, nullptr, false, nullptr);
    const Parabola parabola = ParabolaThroughThree(cm, c0, cp, h);
    sum.sigma_latency_s =
        parabola.curvature > 0 ? std::sqrt(1.0 / parabola.curvature) : std::nan("");
    latency += parabola.vertex_step;
  }
  std::vector<SmoothedState> states;
  problem.Solve(latency, best, &best, &states, true, &sum);
  sum.latency_s = latency;
  sum.W_g = Eigen::Vector3d(best.W_g[0], best.W_g[1], best.W_g[2]);
  const bool known = !o.estimate_geometry;
  internal::TargetFromParams(best, s, known, &sum.O_T_U, &sum.target.markers);
  const Eigen::Matrix3d R_ref = sum.O_T_U.linear();

  // Standard deviations of the outputs: the parameters' covariance through the outputs'
  // Jacobian (central differences in the parameters' tangent spaces).
  const Eigen::MatrixXd& C = problem.covariance();
  const int n_calib = known ? 6 : 3 * M;
  sum.sigma_markers_m.assign(static_cast<size_t>(M), Eigen::Vector3d::Constant(std::nan("")));
  if (C.rows() >= n_calib) {
    Eigen::MatrixXd J(6 + 3 * M, n_calib);
    PoseManifold pm;
    for (int k = 0; k < n_calib; ++k) {
      const double step = 1e-6;
      Params plus = best, minus = best;
      if (known) {
        double d[6] = {0, 0, 0, 0, 0, 0};
        d[k] = step;
        pm.Plus(best.U_T_O, d, plus.U_T_O);
        d[k] = -step;
        pm.Plus(best.U_T_O, d, minus.U_T_O);
      } else {
        plus.U_p[k / 3][k % 3] += step;
        minus.U_p[k / 3][k % 3] -= step;
      }
      J.col(k) =
          (internal::Outputs(plus, s, known, R_ref) - internal::Outputs(minus, s, known, R_ref)) /
          (2 * step);
    }
    const Eigen::MatrixXd Cv = J * C.topLeftCorner(n_calib, n_calib) * J.transpose();
    auto sd = [&Cv](Eigen::Index i) { return std::sqrt(std::max(Cv(i, i), 0.0)); };
    for (int a = 0; a < 6; ++a) sum.sigma_O_T_U[a] = sd(a);
    for (int k = 0; k < M; ++k) {
      for (int a = 0; a < 3; ++a) sum.sigma_markers_m[k][a] = sd(6 + 3 * k + a);
    }
  }
  sum.covariance_sigma_O_T_U = sum.sigma_O_T_U;
  sum.covariance_sigma_W_g = sum.sigma_W_g;
  sum.curvature_sigma_latency_s = sum.sigma_latency_s;
  if (o.bootstrap_replicates > 0) {
    const internal::TargetSpread b =
        internal::BootstrapTarget(s, o, problem.frames(), {best, states, latency, R_ref}, h);
    sum.bootstrap_replicates = b.replicates;
    if (b.replicates >= 2) {
      sum.sigma_method = "bootstrap";
      sum.sigma_O_T_U = b.sigma_outputs.head<6>();
      for (int k = 0; k < M; ++k) sum.sigma_markers_m[k] = b.sigma_outputs.segment<3>(6 + 3 * k);
      sum.sigma_W_g = b.sigma_W_g;
      sum.sigma_latency_s = b.sigma_latency_s;
    } else {
      sum.warnings.push_back("the bootstrap's replicates failed: the sigmas are the covariance's");
    }
  }
  // Marker residuals at the solution.
  double sq = 0.0;
  int nm = 0;
  int gated = 0;
  for (size_t k = 0; k < problem.frames().size(); ++k) {
    const Frame& f = problem.frames()[k];
    const Pose W_T_O = ImuPose(states[k].x) * Inverse(sum.O_T_U);
    for (size_t mi = 0; mi < f.markers.size(); ++mi) {
      if (f.gated[mi]) {
        ++gated;
        continue;
      }
      sq += (W_T_O * sum.target.markers[f.markers[mi].marker] - f.markers[mi].W_p).squaredNorm();
      ++nm;
    }
  }
  sum.markers_gated = gated;
  sum.marker_rms_m = nm ? std::sqrt(sq / nm) : 0.0;
  return sum;
}

}  // namespace mocomp::calib
