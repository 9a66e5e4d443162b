#include "mocomp/calib/pose_suggestion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include <ceres/ceres.h>
#include <Eigen/Cholesky>

#include "mocomp/calib/marker_residual.h"
#include "mocomp/calib/quaternion_manifold.h"
#include "mocomp/core/check.h"
#include "mocomp/core/marker_noise_model.h"

namespace mocomp::calib {
namespace {

using Matrix12d = Eigen::Matrix<double, 12, 12>;
using RowMajor34 = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;
using RowMajor33 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using RowMajor43 = Eigen::Matrix<double, 4, 3, Eigen::RowMajor>;

// The registration as Ceres's parameter blocks (quaternions x, y, z, w).
struct Parameters {
  explicit Parameters(const Pose& W_T_B, const Pose& H_T_M) {
    const Eigen::Quaterniond q_WB(W_T_B.linear()), q_HM(H_T_M.linear());
    W_q_B << q_WB.x(), q_WB.y(), q_WB.z(), q_WB.w();
    H_q_M << q_HM.x(), q_HM.y(), q_HM.z(), q_HM.w();
    W_p_B = W_T_B.translation();
    H_p_M = H_T_M.translation();
  }
  Eigen::Vector4d W_q_B, H_q_M;
  Eigen::Vector3d W_p_B, H_p_M;
};

// J^T J of one marker's whitened residual in the 12 tangent parameters of the solve (rotations
// by QuaternionManifold, in radians).
void AddMarkerInformation(const Parameters& x, const Pose& B_T_H, const Eigen::Vector3d& M_p,
                          const Eigen::Vector3d& W_p, const Eigen::Matrix3d& S, Matrix12d* info) {
  const std::unique_ptr<ceres::CostFunction> cost(MarkerResidual::Create(B_T_H, M_p, W_p, S));
  const double* blocks[4] = {x.W_q_B.data(), x.W_p_B.data(), x.H_q_M.data(), x.H_p_M.data()};
  RowMajor34 J_r_WqB, J_r_HqM;
  RowMajor33 J_r_WpB, J_r_HpM;
  double* jacobians[4] = {J_r_WqB.data(), J_r_WpB.data(), J_r_HqM.data(), J_r_HpM.data()};
  Eigen::Vector3d r;
  cost->Evaluate(blocks, r.data(), jacobians);
  const QuaternionManifold manifold;
  RowMajor43 J_WqB_theta, J_HqM_theta;
  manifold.PlusJacobian(x.W_q_B.data(), J_WqB_theta.data());
  manifold.PlusJacobian(x.H_q_M.data(), J_HqM_theta.data());
  Eigen::Matrix<double, 3, 12> J;
  J << J_r_WqB * J_WqB_theta, J_r_WpB, J_r_HqM * J_HqM_theta, J_r_HpM;
  *info += J.transpose() * J;
}

// log det of a positive semi-definite information, with a ridge far below any determined
// direction so that undetermined ones count (and a sample that determines them wins).
double LogDet(const Matrix12d& info, double ridge) {
  const Eigen::LLT<Matrix12d> llt(info + ridge * Matrix12d::Identity());
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  return 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
}

// Sigmas in RobotWorldHandEyeSummary's order from the information's inverse.
void Sigmas(const Matrix12d& info, double ridge, Vector6d* sigma_W_T_B, Vector6d* sigma_H_T_M) {
  const Matrix12d C = (info + ridge * Matrix12d::Identity()).inverse();
  const Eigen::Matrix<double, 12, 1> sd = C.diagonal().cwiseMax(0.0).cwiseSqrt();
  *sigma_W_T_B << sd.segment<3>(3), sd.segment<3>(0);
  *sigma_H_T_M << sd.segment<3>(9), sd.segment<3>(6);
}

}  // namespace

bool PoseSuggestionOptions::IsValid(std::string* why) const {
  const bool ok = count >= 1;
  if (!ok && why) *why = "count must be >= 1";
  return ok;
}

PoseSuggestionSummary SuggestPoses(const CalibrationSession& session, const Pose& W_T_B,
                                   const Pose& H_T_M, const std::vector<JointVector>& candidates,
                                   const PoseSuggestionOptions& options) {
  ThrowUnlessValid(options, "PoseSuggestionOptions");
  MOCOMP_THROW_UNLESS(!candidates.empty(), "pose suggestion: no candidate configurations");
  const SerialChain chain(session.chain);
  const MarkerNoiseModel noise(session.ots.noise_lateral_m, session.ots.noise_along_m,
                               session.ots.W_cameras);
  const Parameters x(W_T_B, H_T_M);
  const std::vector<Eigen::Vector3d>& M_p = session.robot_markers.markers;

  // The information of the samples so far: their usable markers, as the calibration weighs them.
  Matrix12d info = Matrix12d::Zero();
  for (const CalibrationSample& s : session.samples) {
    if (s.q.size() != chain.num_joints() || !s.q.allFinite()) continue;
    const Pose B_T_H = chain.ForwardKinematics(s.q);
    for (const MarkerObservation& m : s.markers) {
      if (m.marker < 0 || m.marker >= static_cast<int>(M_p.size()) || !m.W_p.allFinite() ||
          m.quality < session.ots.quality_min) {
        continue;
      }
      AddMarkerInformation(x, B_T_H, M_p[m.marker], m.W_p, noise.Whitening(m.W_p), &info);
    }
  }
  // Each candidate's information, from every marker of the body where it would be seen.
  std::vector<Matrix12d> candidate_info(candidates.size(), Matrix12d::Zero());
  double scale = info.trace();
  for (size_t c = 0; c < candidates.size(); ++c) {
    const JointVector& q = candidates[c];
    MOCOMP_THROW_UNLESS(q.size() == chain.num_joints() && q.allFinite(),
                        "pose suggestion: candidate " << c << " needs " << chain.num_joints()
                                                      << " finite joint values");
    const Pose B_T_H = chain.ForwardKinematics(q);
    for (const Eigen::Vector3d& p : M_p) {
      const Eigen::Vector3d W_p = W_T_B * B_T_H * H_T_M * p;
      AddMarkerInformation(x, B_T_H, p, W_p, noise.Whitening(W_p), &candidate_info[c]);
    }
    scale = std::max(scale, candidate_info[c].trace());
  }
  const double ridge = 1e-12 * scale / 12.0;

  PoseSuggestionSummary out;
  Sigmas(info, ridge, &out.sigma_W_T_B, &out.sigma_H_T_M);
  std::vector<bool> taken(candidates.size(), false);
  double log_det = LogDet(info, ridge);
  const int n = std::min<int>(options.count, static_cast<int>(candidates.size()));
  for (int k = 0; k < n; ++k) {
    int best = -1;
    double best_log_det = -std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < candidates.size(); ++c) {
      if (taken[c]) continue;
      const double v = LogDet(info + candidate_info[c], ridge);
      if (v > best_log_det) {
        best_log_det = v;
        best = static_cast<int>(c);
      }
    }
    if (best < 0) break;  // no candidate adds a finite information
    taken[best] = true;
    info += candidate_info[best];
    PoseSuggestion s;
    s.candidate = best;
    s.q = candidates[best];
    s.information_gain_nats = 0.5 * (best_log_det - log_det);
    Sigmas(info, ridge, &s.sigma_W_T_B, &s.sigma_H_T_M);
    out.suggestions.push_back(s);
    log_det = best_log_det;
  }
  return out;
}

std::vector<JointVector> SampleCandidateConfigurations(const std::vector<DhJoint>& chain,
                                                       const JointVector& q_lo,
                                                       const JointVector& q_hi, int count,
                                                       uint64_t seed,
                                                       const Eigen::AlignedBox3d* Bk_box) {
  MOCOMP_THROW_UNLESS(count >= 1, "candidate sampling: count must be >= 1");
  const SerialChain arm(chain);
  MOCOMP_THROW_UNLESS(
      q_lo.size() == arm.num_joints() && q_hi.size() == arm.num_joints(),
      "candidate sampling: the joint ranges need " << arm.num_joints() << " values");
  const JointVector lo = q_lo.cwiseMax(arm.q_min()), hi = q_hi.cwiseMin(arm.q_max());
  MOCOMP_THROW_UNLESS((lo.array() <= hi.array()).all(),
                      "candidate sampling: the joint ranges lie outside the joint limits");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<JointVector> out;
  for (long draw = 0; draw < 100L * count && static_cast<int>(out.size()) < count; ++draw) {
    JointVector q(arm.num_joints());
    for (int i = 0; i < arm.num_joints(); ++i) q[i] = lo[i] + unit(rng) * (hi[i] - lo[i]);
    if (Bk_box && !Bk_box->contains(arm.ForwardKinematics(q).translation())) continue;
    out.push_back(q);
  }
  return out;
}

}  // namespace mocomp::calib
