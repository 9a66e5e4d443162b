#include "target_calibration_problem.h"

#include <algorithm>

#include <ceres/ceres.h>
#include <ceres/sphere_manifold.h>

#include "mocomp/calib/imu_preintegration.h"
#include "mocomp/calib/smoother_factors.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib::internal {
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

}  // namespace

Pose FrameFromMarkers(const Eigen::Vector3d& m0, const Eigen::Vector3d& m1,
                      const Eigen::Vector3d& m2) {
  const Eigen::Vector3d x = (m1 - m0).normalized();
  const Eigen::Vector3d z = x.cross(m2 - m0).normalized();
  Pose U_T_O = Pose::Identity();
  U_T_O.linear() << x, z.cross(x), z;
  U_T_O.translation() = m0;
  return U_T_O;
}

void CalibrationProblem::ClearGate() {
  for (Frame& f : frames_) f.gated.assign(f.markers.size(), false);
}

double CalibrationProblem::Solve(double latency, const Params& start, Params* out,
                                 std::vector<SmoothedState>* states, bool covariance,
                                 TargetCalibrationSummary* sum, bool gate) {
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
    // The states of the last solution, moved along their velocity by the latency change.
    EkfState x = start_[k].x;
    x.W_p_U -= x.W_v_U * (latency - start_latency_);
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
  // The marker fits start the states close; from Ceres' default first radius (1e4) the first
  // ten iterations only widen it (the same solutions in 40 % fewer iterations).
  so.initial_trust_region_radius = 1e12;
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
  if (cs.termination_type == ceres::CONVERGENCE) {
    for (size_t k = 0; k < n; ++k) start_[k].x = b[k].Get();
    start_latency_ = latency;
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

}  // namespace mocomp::calib::internal
