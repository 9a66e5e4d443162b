#include "mocomp/calib/target_calibration.h"

#include "golden_section.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ceres/ceres.h>
#include <ceres/sphere_manifold.h>
#include <Eigen/SVD>

#include "mocomp/calib/imu_preintegration.h"
#include "mocomp/calib/smoother_factors.h"
#include "mocomp/calib/windowed_smoother.h"  // SmoothedState
#include "mocomp/core/check.h"
#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {

bool TargetCalibrationOptions::IsValid(std::string* why) const {
  const bool ok = latency_search_s > 0.0 && latency_tolerance_s > 0.0 && max_iterations > 0;
  if (!ok && why)
    *why = "latency_search_s, latency_tolerance_s and max_iterations must be positive";
  return ok;
}

namespace {

// A marker whose position U_p = U_T_O O_p follows from the geometry in O and the unknown U_T_O.
struct KnownGeometryMarkerResidual {
  Eigen::Vector3d O_p, W_z;
  Eigen::Matrix3d W;
  template <typename T>
  bool operator()(const T* pose, const T* U_T_O, T* residual) const {
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const V3> p(pose), p_UO(U_T_O);
    const Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3), q_UO(U_T_O + 3);
    const V3 U_p = q_UO * O_p.cast<T>() + p_UO;
    Eigen::Map<V3> out(residual);
    out = W.cast<T>() * (p + q * U_p - W_z.cast<T>());
    return true;
  }
};

// O defined by three markers in U: origin at m0, x towards m1, z normal to the plane.
Pose FrameFromMarkers(const Eigen::Vector3d& m0, const Eigen::Vector3d& m1,
                      const Eigen::Vector3d& m2) {
  const Eigen::Vector3d x = (m1 - m0).normalized();
  const Eigen::Vector3d z = x.cross(m2 - m0).normalized();
  Pose U_T_O = Pose::Identity();
  U_T_O.linear() << x, z.cross(x), z;
  U_T_O.translation() = m0;
  return U_T_O;
}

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

// The target's parameters as Ceres blocks.
struct Params {
  double U_T_O[7] = {0, 0, 0, 0, 0, 0, 1};  // known geometry
  std::vector<std::array<double, 3>> U_p;   // unknown geometry
  double W_g[3] = {0, 0, -9.81};
};

struct Frame {
  double t_rx;
  std::vector<MarkerObservation> markers;
  std::vector<bool> gated;  // left out as outliers
};

// The calibration's Ceres problem over fixed frames, solved at a given latency.
class CalibrationProblem {
 public:
  CalibrationProblem(const TrackingSession& s, const TargetCalibrationOptions& o,
                     std::vector<Frame> frames, std::vector<SmoothedState> init,
                     double init_latency)
      : s_(s),
        o_(o),
        frames_(std::move(frames)),
        init_(std::move(init)),
        init_latency_(init_latency),
        noise_(s.filter.ots.noise_lateral_m, s.filter.ots.noise_along_m, s.filter.ots.W_cameras) {}

  // Solves at a latency, from `start`; returns the final cost and the solution in *out.
  double Solve(double latency, const Params& start, Params* out, std::vector<SmoothedState>* states,
               bool covariance, TargetCalibrationSummary* sum, bool gate = false) {
    Params p = start;
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    PoseManifold pose_manifold;
    ceres::SphereManifold<3> sphere;
    const size_t n = frames_.size();
    std::vector<SmootherStateBlocks> b(n);
    std::vector<double> t(n);
    for (size_t k = 0; k < n; ++k) {
      t[k] = frames_[k].t_rx - latency;
      // The states of the starting solution, moved along their velocity by the latency change.
      EkfState x = init_[k].x;
      x.W_p_U -= x.W_v_U * (latency - init_latency_);
      b[k].Set(x);
      problem.AddParameterBlock(b[k].pose, 7, &pose_manifold);
    }
    const bool known = !o_.estimate_geometry;
    if (known) problem.AddParameterBlock(p.U_T_O, 7, &pose_manifold);
    problem.AddParameterBlock(p.W_g, 3, &sphere);
    ceres::HuberLoss* huber = new ceres::HuberLoss(3.0);  // owned by the problem (first use)
    bool huber_owned = false;
    std::vector<std::pair<std::pair<size_t, size_t>, ceres::ResidualBlockId>> marker_blocks;
    for (size_t k = 0; k < n; ++k) {
      for (size_t mi = 0; mi < frames_[k].markers.size(); ++mi) {
        const MarkerObservation& m = frames_[k].markers[mi];
        if (frames_[k].gated[mi]) continue;
        const Eigen::Matrix3d W = noise_.Whitening(m.W_p);
        ceres::CostFunction* f;
        double* calib_block;
        if (known) {
          f = new ceres::AutoDiffCostFunction<KnownGeometryMarkerResidual, 3, 7, 7>(
              new KnownGeometryMarkerResidual{s_.filter.target.markers[m.marker], m.W_p, W});
          calib_block = p.U_T_O;
        } else {
          f = MakeFreeMarkerFactor(m.W_p, noise_.Covariance(m.W_p));
          calib_block = p.U_p[m.marker].data();
        }
        marker_blocks.push_back(
            {{k, mi}, problem.AddResidualBlock(f, huber, b[k].pose, calib_block)});
        huber_owned = true;
      }
    }
    if (!huber_owned) delete huber;
    for (size_t k = 0; k + 1 < n; ++k) {
      const EkfState xk = b[k].Get();
      ImuPreintegration pre(s_.filter.imu.gyro_noise_density, s_.filter.imu.accel_noise_density,
                            xk.U_b_a, xk.U_b_w);
      if (!PreintegrateBetween(s_.imu, t[k], t[k + 1], &pre)) continue;
      problem.AddResidualBlock(MakeImuGravityFactor(pre), nullptr, b[k].pose, b[k].velocity,
                               b[k].bias, b[k + 1].pose, b[k + 1].velocity, p.W_g);
      problem.AddResidualBlock(
          MakeBiasWalkFactor(std::max(s_.filter.imu.accel_bias_walk, 1e-9),
                             std::max(s_.filter.imu.gyro_bias_walk, 1e-9), t[k + 1] - t[k]),
          nullptr, b[k].bias, b[k + 1].bias);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.max_num_iterations = o_.max_iterations;
    so.function_tolerance = 1e-10;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary cs;
    ceres::Solve(so, &problem, &cs);
    if (gate && cs.termination_type == ceres::CONVERGENCE) {
      // Reflections that look like markers: beyond the chi-square gate (3 dof, 99.9 %) they are
      // left out of this and every later solve.
      bool removed = false;
      for (const auto& [where, id] : marker_blocks) {
        double c = 0.0;
        problem.EvaluateResidualBlock(id, false, &c, nullptr, nullptr);
        if (2.0 * c > 16.27) {
          frames_[where.first].gated[where.second] = true;
          problem.RemoveResidualBlock(id);
          removed = true;
        }
      }
      if (removed) ceres::Solve(so, &problem, &cs);
    }
    if (sum) {
      sum->converged = cs.termination_type == ceres::CONVERGENCE;
      sum->message = cs.BriefReport();
      sum->states = static_cast<int>(n);
    }
    if (states) {
      states->resize(n);
      for (size_t k = 0; k < n; ++k) {
        (*states)[k].t_s = t[k];
        (*states)[k].x = b[k].Get();
      }
    }
    if (covariance && sum) {
      std::vector<const double*> blocks;
      if (known) blocks.push_back(p.U_T_O);
      for (auto& m : p.U_p) blocks.push_back(m.data());
      blocks.push_back(p.W_g);
      ceres::Covariance::Options co;
      ceres::Covariance cov(co);
      std::vector<std::pair<const double*, const double*>> pairs;
      for (size_t i = 0; i < blocks.size(); ++i) {
        for (size_t j = i; j < blocks.size(); ++j)
          pairs.emplace_back(blocks[i], blocks[j]);  // no (b, a) duplicates
      }
      if (cov.Compute(pairs, &problem)) {
        int dim = 0;
        std::vector<int> off, size;
        for (const double* a : blocks) {
          off.push_back(dim);
          size.push_back(problem.ParameterBlockTangentSize(a));
          dim += size.back();
        }
        cov_.setZero(dim, dim);
        for (size_t i = 0; i < blocks.size(); ++i) {
          for (size_t j = i; j < blocks.size(); ++j) {
            Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> C(size[i],
                                                                                     size[j]);
            cov.GetCovarianceBlockInTangentSpace(blocks[i], blocks[j], C.data());
            cov_.block(off[i], off[j], size[i], size[j]) = C;
            cov_.block(off[j], off[i], size[j], size[i]) = C.transpose();
          }
        }
        // W_g's tangent basis: the sphere's; its covariance in W from the plus Jacobian.
        Eigen::Matrix<double, 3, 2, Eigen::RowMajor> Jg;
        sphere.PlusJacobian(p.W_g, Jg.data());
        const Eigen::Matrix2d Cg = cov_.bottomRightCorner<2, 2>();
        sum->sigma_W_g = (Jg * Cg * Jg.transpose()).diagonal().cwiseSqrt();
      } else {
        sum->warnings.push_back(
            "the covariance could not be computed (rank deficient: too little "
            "rotation in the session?)");
        cov_.resize(0, 0);
      }
    }
    *out = p;
    return cs.final_cost;
  }

  const Eigen::MatrixXd& covariance() const { return cov_; }
  const std::vector<Frame>& frames() const { return frames_; }

 private:
  const TrackingSession& s_;
  const TargetCalibrationOptions& o_;
  std::vector<Frame> frames_;
  std::vector<SmoothedState> init_;
  double init_latency_;
  MarkerNoiseModel noise_;
  Eigen::MatrixXd cov_;
};

// O_T_U and the markers in O from the parameters.
void TargetFromParams(const Params& p, const TrackingSession& s, bool known, Pose* O_T_U,
                      std::vector<Eigen::Vector3d>* O_markers) {
  Pose U_T_O = Pose::Identity();
  std::vector<Eigen::Vector3d> U_p;
  if (known) {
    U_T_O.linear() = Eigen::Quaterniond(p.U_T_O[6], p.U_T_O[3], p.U_T_O[4], p.U_T_O[5])
                         .normalized()
                         .toRotationMatrix();
    U_T_O.translation() << p.U_T_O[0], p.U_T_O[1], p.U_T_O[2];
    for (const auto& m : s.filter.target.markers) U_p.push_back(U_T_O * m);
  } else {
    for (const auto& m : p.U_p) U_p.emplace_back(m[0], m[1], m[2]);
    U_T_O = FrameFromMarkers(U_p[0], U_p[1], U_p[2]);
  }
  *O_T_U = Inverse(U_T_O);
  O_markers->clear();
  for (const auto& m : U_p) O_markers->push_back(*O_T_U * m);
}

// The reported quantities from the parameters: O_T_U (its rotation as Log(R_ref^T R), the
// perturbation on the right of R_ref, as the sigmas are defined), then the markers in O.
Eigen::VectorXd Outputs(const Params& p, const TrackingSession& s, bool known,
                        const Eigen::Matrix3d& R_ref) {
  Pose O_T_U;
  std::vector<Eigen::Vector3d> O_markers;
  TargetFromParams(p, s, known, &O_T_U, &O_markers);
  Eigen::VectorXd v(6 + 3 * O_markers.size());
  v.head<3>() = O_T_U.translation();
  v.segment<3>(3) = LogSo3(R_ref.transpose() * O_T_U.linear());
  for (size_t j = 0; j < O_markers.size(); ++j) v.segment<3>(6 + 3 * j) = O_markers[j];
  return v;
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
  }
  if (o.estimate_latency) {
    // The cost near its minimum is a parabola in the latency: three solves h apart give its
    // curvature (the sigma) and its vertex, which refines the search's bracket (its tolerance
    // is of the order of the sigma itself).
    const double h = 2e-3;
    Params tmp;
    const double c0 = problem.Solve(latency, best, &best, nullptr, false, nullptr);
    const double cp = problem.Solve(latency + h, best, &tmp, nullptr, false, nullptr);
    const double cm = problem.Solve(latency - h, best, &tmp, nullptr, false, nullptr);
    const double curvature = (cp - 2.0 * c0 + cm) / (h * h);
    sum.sigma_latency_s = curvature > 0 ? std::sqrt(1.0 / curvature) : std::nan("");
    if (curvature > 0) latency -= std::clamp((cp - cm) / (2.0 * h * curvature), -h, h);
  }
  std::vector<SmoothedState> states;
  problem.Solve(latency, best, &best, &states, true, &sum);
  sum.latency_s = latency;
  sum.W_g = Eigen::Vector3d(best.W_g[0], best.W_g[1], best.W_g[2]);
  const bool known = !o.estimate_geometry;
  TargetFromParams(best, s, known, &sum.O_T_U, &sum.target.markers);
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
      const double h = 1e-6;
      Params plus = best, minus = best;
      if (known) {
        double d[6] = {0, 0, 0, 0, 0, 0};
        d[k] = h;
        pm.Plus(best.U_T_O, d, plus.U_T_O);
        d[k] = -h;
        pm.Plus(best.U_T_O, d, minus.U_T_O);
      } else {
        plus.U_p[k / 3][k % 3] += h;
        minus.U_p[k / 3][k % 3] -= h;
      }
      J.col(k) = (Outputs(plus, s, known, R_ref) - Outputs(minus, s, known, R_ref)) / (2 * h);
    }
    const Eigen::MatrixXd Cv = J * C.topLeftCorner(n_calib, n_calib) * J.transpose();
    auto sd = [&Cv](Eigen::Index i) { return std::sqrt(std::max(Cv(i, i), 0.0)); };
    for (int a = 0; a < 6; ++a) sum.sigma_O_T_U[a] = sd(a);
    for (int k = 0; k < M; ++k) {
      for (int a = 0; a < 3; ++a) sum.sigma_markers_m[k][a] = sd(6 + 3 * k + a);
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
