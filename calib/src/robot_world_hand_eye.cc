#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/calib/marker_residual.h"
#include "mocomp/calib/pose_pair_calibration.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <ceres/ceres.h>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "mocomp/calib/quaternion_manifold.h"
#include "mocomp/core/check.h"
#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/se3.h"
#include "tangent_covariance.h"

namespace mocomp::calib {
namespace {

MarkerNoiseModel NoiseModel(const CalibrationSession& p) {
  return MarkerNoiseModel(p.ots.noise_lateral_m, p.ots.noise_along_m, p.ots.W_cameras);
}

// The Jacobian of the problem's residuals (no loss) in the tangent spaces of `params`, dense.
Eigen::MatrixXd DenseJacobian(ceres::Problem& problem, const std::vector<double*>& params) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = params;
  eo.apply_loss_function = false;
  ceres::CRSMatrix crs;
  problem.Evaluate(eo, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
  }
  return J;
}

bool Usable(const CalibrationSession& p, const MarkerObservation& m) {
  return m.marker >= 0 && m.marker < static_cast<int>(p.robot_markers.markers.size()) &&
         m.W_p.allFinite() && m.quality >= p.ots.quality_min;
}

// OpenCV's closed form in pose-pair form, A_i X = Z B_i, with A_i = M_T_W (the tracker's view
// of the body it sees), B_i = H_T_B, X = W_T_B and Z = M_T_H.
bool MarkerClosedForm(const std::vector<Pose>& W_T_M, const std::vector<Pose>& B_T_H,
                      const std::string& method, Pose* W_T_B, Pose* H_T_M) {
  std::vector<Pose> A, B;
  for (size_t i = 0; i < W_T_M.size(); ++i) {
    A.push_back(Inverse(W_T_M[i]));
    B.push_back(Inverse(B_T_H[i]));
  }
  Pose M_T_H;
  if (!ClosedFormAxZb(A, B, method, W_T_B, &M_T_H)) return false;
  *H_T_M = Inverse(M_T_H);
  return true;
}

// Zero-mean Gaussian priors on the DH corrections: r_k = dh_k / sigma_k.
class DhPrior : public ceres::CostFunction {
 public:
  explicit DhPrior(Eigen::VectorXd inv_sigma) : inv_sigma_(std::move(inv_sigma)) {
    set_num_residuals(static_cast<int>(inv_sigma_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int32_t>(inv_sigma_.size()));
  }
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    const Eigen::Index m = inv_sigma_.size();
    for (Eigen::Index k = 0; k < m; ++k) r[k] = inv_sigma_[k] * x[0][k];
    if (J && J[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          J[0], m, m) = inv_sigma_.asDiagonal();
    }
    return true;
  }

 private:
  Eigen::VectorXd inv_sigma_;
};

// Residuals per sample (metric, m) and outliers by their whitened RMS.
void ResidualStatistics(const CalibrationSession& p, const std::vector<Pose>& B_T_H,
                        const RobotWorldHandEyeOptions& o, RobotWorldHandEyeSummary* out) {
  RobotWorldHandEyeSummary& sum = *out;
  sum.max_residual_m = 0.0;
  sum.outlier_samples.clear();
  sum.sample_rms_m.assign(p.samples.size(), 0.0);
  std::vector<double> white(p.samples.size(), 0.0);
  std::vector<int> count(p.samples.size(), 0);
  double total = 0.0;
  int n = 0;
  const MarkerNoiseModel noise = NoiseModel(p);
  for (size_t i = 0; i < p.samples.size(); ++i) {
    const Pose W_T_M_i = sum.W_T_B * B_T_H[i] * sum.H_T_M;
    for (const MarkerObservation& m : p.samples[i].markers) {
      if (!Usable(p, m)) continue;
      const Eigen::Vector3d e = m.W_p - W_T_M_i * p.robot_markers.markers[m.marker];
      sum.sample_rms_m[i] += e.squaredNorm();
      white[i] = std::max(white[i], (noise.Whitening(m.W_p) * e).squaredNorm());
      ++count[i];
      total += e.squaredNorm();
      sum.max_residual_m = std::max(sum.max_residual_m, e.norm());
      ++n;
    }
  }
  for (size_t i = 0; i < p.samples.size(); ++i) {
    if (!count[i]) continue;
    sum.sample_rms_m[i] = std::sqrt(sum.sample_rms_m[i] / count[i]);
    // A sample is an outlier when one of its markers is further than outlier_sigmas from its
    // prediction in its own noise metric (a bumped or mislabelled marker).
    if (std::sqrt(white[i]) > o.outlier_sigmas) sum.outlier_samples.push_back(static_cast<int>(i));
  }
  sum.rms_residual_m = n ? std::sqrt(total / n) : 0.0;
}

const char* const kDhNames[4] = {"a", "alpha", "d", "theta offset"};

// The distributed error model: one Ceres problem for the registration and the DH corrections
// with their priors, started from the registration alone. Corrections in the null space of the
// data's Jacobian are held at zero (column-pivoted QR on the null space picks which).
void EstimateKinematics(const CalibrationSession& p, const RobotWorldHandEyeOptions& o,
                        double* W_q_B, double* W_p_B, double* H_q_M, double* H_p_M,
                        RobotWorldHandEyeSummary* sum) {
  const int n = static_cast<int>(p.chain.size()), m = 4 * n;
  std::vector<double> dh(static_cast<size_t>(m), 0.0);
  ceres::Problem problem;
  const MarkerNoiseModel noise = NoiseModel(p);
  for (const CalibrationSample& s : p.samples) {
    for (const MarkerObservation& mk : s.markers) {
      if (!Usable(p, mk)) continue;
      problem.AddResidualBlock(
          KinematicMarkerResidual::Create(p.chain, s.q, p.robot_markers.markers[mk.marker], mk.W_p,
                                          noise.Whitening(mk.W_p)),
          new ceres::HuberLoss(o.huber_sigmas),
          std::vector<double*>{W_q_B, W_p_B, H_q_M, H_p_M, dh.data()});
    }
  }
  problem.SetManifold(W_q_B, new QuaternionManifold);
  problem.SetManifold(H_q_M, new QuaternionManifold);
  const std::vector<double*> params = {W_q_B, W_p_B, H_q_M, H_p_M, dh.data()};
  auto jacobian = [&]() { return DenseJacobian(problem, params); };

  // Which corrections the data see, with the registration free.
  // The eigen-decomposition of J^T J (its eigenvalues are the squared singular values of J):
  // much cheaper than an SVD of the tall J.
  const Eigen::MatrixXd J0 = jacobian();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J0.transpose() * J0);
  const Eigen::VectorXd ev = eig.eigenvalues();  // ascending
  int null_dim = 0;
  for (int k = 0; k < ev.size(); ++k) null_dim += ev[k] <= 1e-14 * ev[ev.size() - 1];
  std::vector<int> fixed;
  if (null_dim > 0) {
    const Eigen::MatrixXd N = eig.eigenvectors().leftCols(null_dim).bottomRows(m).transpose();
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(N);
    for (int k = 0; k < N.rows(); ++k) fixed.push_back(qr.colsPermutation().indices()[k]);
    std::sort(fixed.begin(), fixed.end());
  }
  for (int k : fixed) {
    sum->fixed_kinematic_parameters.push_back("joint " + std::to_string(k / 4 + 1) + " " +
                                              kDhNames[k % 4]);
  }
  if (!fixed.empty()) {
    std::string names;
    for (const std::string& f : sum->fixed_kinematic_parameters)
      names += (names.empty() ? "" : ", ") + f;
    sum->warnings.push_back(
        "kinematic corrections not observable with W_T_B and H_T_M free, held at "
        "zero: " +
        names);
  }

  Eigen::VectorXd inv_sigma(m);
  for (int k = 0; k < m; ++k) {
    inv_sigma[k] = 1.0 / ((k % 2 == 0) ? o.prior_dh_length_m : o.prior_dh_angle_rad);
  }
  problem.AddResidualBlock(new DhPrior(inv_sigma), nullptr, dh.data());
  if (static_cast<int>(fixed.size()) == m) {
    problem.SetParameterBlockConstant(dh.data());
  } else if (!fixed.empty()) {
    problem.SetManifold(dh.data(), new ceres::SubsetManifold(m, fixed));
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-10;  // the registration-only solve before was tight already
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary cs;
  ceres::Solve(so, &problem, &cs);
  sum->converged =
      sum->converged && cs.IsSolutionUsable() && cs.termination_type == ceres::CONVERGENCE;
  sum->message += "; with kinematics: " + cs.message;
  sum->iterations += static_cast<int>(cs.iterations.size());
  sum->W_T_B.linear() =
      Eigen::Quaterniond(W_q_B[3], W_q_B[0], W_q_B[1], W_q_B[2]).normalized().toRotationMatrix();
  sum->W_T_B.translation() << W_p_B[0], W_p_B[1], W_p_B[2];
  sum->H_T_M.linear() =
      Eigen::Quaterniond(H_q_M[3], H_q_M[0], H_q_M[1], H_q_M[2]).normalized().toRotationMatrix();
  sum->H_T_M.translation() << H_p_M[0], H_p_M[1], H_p_M[2];
  sum->dh_correction = Eigen::Map<const Eigen::VectorXd>(dh.data(), m);
  sum->chain = p.chain;
  for (int i = 0; i < n; ++i) {
    DhJoint& j = sum->chain[static_cast<size_t>(i)];
    j.a_m += dh[4 * i];
    j.alpha_rad += dh[4 * i + 1];
    j.d_m += dh[4 * i + 2];
    j.theta_offset_rad += dh[4 * i + 3];
  }

  // Covariance of everything from the data and the priors; the registration's part replaces
  // the registration-only one (it is larger: the corrections take some of the information).
  // The free corrections only (the subset manifold; a constant block has no covariance).
  std::vector<const double*> blocks = {W_q_B, W_p_B, H_q_M, H_p_M};
  if (static_cast<int>(fixed.size()) < m) blocks.push_back(dh.data());
  Eigen::MatrixXd C;
  if (!TangentCovariance(problem, blocks, &C)) {
    sum->warnings.push_back("the covariance with the kinematic corrections could not be computed");
    C = Eigen::MatrixXd::Constant(12 + m - static_cast<int>(fixed.size()),
                                  12 + m - static_cast<int>(fixed.size()), std::nan(""));
  }
  const Eigen::VectorXd sd = C.diagonal().cwiseMax(0.0).cwiseSqrt();
  sum->sigma_W_T_B << sd.segment<3>(3), sd.segment<3>(0);
  sum->sigma_H_T_M << sd.segment<3>(9), sd.segment<3>(6);
  for (int a = 0; a < 12; ++a) {
    for (int b = 0; b < 12; ++b) {
      sum->correlation(a, b) = sd[a] > 0 && sd[b] > 0 ? C(a, b) / (sd[a] * sd[b]) : 0.0;
    }
  }
  sum->sigma_dh_correction = Eigen::VectorXd::Zero(m);
  int col = 12;
  for (int k = 0; k < m; ++k) {
    if (!std::binary_search(fixed.begin(), fixed.end(), k)) sum->sigma_dh_correction[k] = sd[col++];
  }
}

}  // namespace

bool RobotWorldHandEyeOptions::IsValid(std::string* why) const {
  const bool ok = huber_sigmas > 0.0 && outlier_sigmas > 0.0 && max_iterations > 0 &&
                  max_sigma_m > 0.0 && max_sigma_rad > 0.0;
  if (!ok && why)
    *why = "huber_sigmas, outlier_sigmas, max_iterations and the sigma limits must be positive";
  return ok;
}

bool ClosedFormRobotWorldHandEye(const CalibrationSession& p, const std::string& method,
                                 Pose* W_T_B, Pose* H_T_M) {
  MOCOMP_THROW_UNLESS(method == "shah" || method == "li",
                      "closed form: method shah or li expected, not '" << method << "'");
  const SerialChain chain(p.chain);
  std::vector<Pose> W_T_M, B_T_H;
  for (const CalibrationSample& s : p.samples) {
    const PointSetFitResult fit = FitPointSet(
        p.robot_markers, s.markers.data(), static_cast<int>(s.markers.size()), p.ots.quality_min);
    if (!fit.ok) continue;
    W_T_M.push_back(fit.W_T_body);
    B_T_H.push_back(chain.ForwardKinematics(s.q));
  }
  if (W_T_M.size() < 3) return false;
  return MarkerClosedForm(W_T_M, B_T_H, method, W_T_B, H_T_M);
}

CalibrationSession SubsetOfSamples(const CalibrationSession& p, size_t begin, size_t end) {
  CalibrationSession q = p;
  end = std::min(end, p.samples.size());
  begin = std::min(begin, end);
  q.samples.assign(p.samples.begin() + static_cast<long>(begin),
                   p.samples.begin() + static_cast<long>(end));
  return q;
}

double MarkerPredictionRms(const CalibrationSession& p, const Pose& W_T_B, const Pose& H_T_M,
                           const std::vector<DhJoint>* kinematics, int* num_markers) {
  const SerialChain chain(kinematics ? *kinematics : p.chain);
  double sum = 0.0;
  int n = 0;
  for (const CalibrationSample& s : p.samples) {
    const Pose W_T_M = W_T_B * chain.ForwardKinematics(s.q) * H_T_M;
    for (const MarkerObservation& m : s.markers) {
      if (!Usable(p, m)) continue;
      sum += (m.W_p - W_T_M * p.robot_markers.markers[m.marker]).squaredNorm();
      ++n;
    }
  }
  if (num_markers) *num_markers = n;
  return n ? std::sqrt(sum / n) : std::nan("");
}

namespace {

// The solve at the session's noise taken as known.
RobotWorldHandEyeSummary SolveAtKnownNoise(const CalibrationSession& p,
                                           const RobotWorldHandEyeOptions& o) {
  MOCOMP_THROW_UNLESS(!p.samples.empty(), "calibration: no samples");
  MOCOMP_THROW_UNLESS(p.robot_markers.markers.size() >= 3,
                      "calibration: the robot body needs 3 or more markers, it has "
                          << p.robot_markers.markers.size());
  const SerialChain chain(p.chain);
  RobotWorldHandEyeSummary sum;

  // Forward kinematics and a fitted marker-body pose per sample (for the closed-form start).
  std::vector<Pose> B_T_H, W_T_M;
  std::vector<int> fitted;
  for (size_t i = 0; i < p.samples.size(); ++i) {
    const CalibrationSample& s = p.samples[i];
    MOCOMP_THROW_UNLESS(s.q.size() == chain.num_joints(),
                        "calibration: sample " << i << " has " << s.q.size() << " joints, "
                                               << chain.num_joints() << " expected");
    MOCOMP_THROW_UNLESS(s.q.allFinite(), "calibration: sample " << i << " has non-finite joints");
    B_T_H.push_back(chain.ForwardKinematics(s.q));
    const PointSetFitResult fit = FitPointSet(
        p.robot_markers, s.markers.data(), static_cast<int>(s.markers.size()), p.ots.quality_min);
    if (fit.ok) {
      fitted.push_back(static_cast<int>(i));
      W_T_M.push_back(fit.W_T_body);
    }
  }
  if (fitted.size() < 10) {
    sum.warnings.push_back("only " + std::to_string(fitted.size()) +
                           " samples with 3+ markers: 10 or more are advisable");
  }
  MOCOMP_THROW_UNLESS(fitted.size() >= 3,
                      "calibration: fewer than 3 samples with 3+ usable markers");

  Pose W_T_B = Pose::Identity(), H_T_M = Pose::Identity();
  std::vector<Pose> B_T_H_fitted;
  for (int i : fitted) B_T_H_fitted.push_back(B_T_H[i]);
  sum.start = "fallback";
  if (o.opencv_start && MarkerClosedForm(W_T_M, B_T_H_fitted, "shah", &W_T_B, &H_T_M)) {
    sum.start = "opencv-shah";
  } else {
    W_T_B = W_T_M[0] * Inverse(B_T_H_fitted[0]);
  }

  Eigen::Quaterniond q_WB(W_T_B.linear()), q_HM(H_T_M.linear());
  double W_q_B[4] = {q_WB.x(), q_WB.y(), q_WB.z(), q_WB.w()};
  double H_q_M[4] = {q_HM.x(), q_HM.y(), q_HM.z(), q_HM.w()};
  double W_p_B[3] = {W_T_B.translation().x(), W_T_B.translation().y(), W_T_B.translation().z()};
  double H_p_M[3] = {H_T_M.translation().x(), H_T_M.translation().y(), H_T_M.translation().z()};

  ceres::Problem problem;
  std::vector<std::pair<int, ceres::ResidualBlockId>> blocks;
  const MarkerNoiseModel noise = NoiseModel(p);
  for (size_t i = 0; i < p.samples.size(); ++i) {
    for (const MarkerObservation& m : p.samples[i].markers) {
      if (!Usable(p, m)) continue;
      const Eigen::Matrix3d S = noise.Whitening(m.W_p);  // S^T S = Sigma^-1
      blocks.push_back(
          {static_cast<int>(i),
           problem.AddResidualBlock(
               MarkerResidual::Create(B_T_H[i], p.robot_markers.markers[m.marker], m.W_p, S),
               new ceres::HuberLoss(o.huber_sigmas), W_q_B, W_p_B, H_q_M, H_p_M)});
    }
  }
  problem.SetManifold(W_q_B, new QuaternionManifold);
  problem.SetManifold(H_q_M, new QuaternionManifold);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  ceres::Solver::Summary cs;
  ceres::Solve(so, &problem, &cs);
  sum.converged = cs.IsSolutionUsable() && cs.termination_type == ceres::CONVERGENCE;
  sum.message = cs.message;
  sum.iterations = static_cast<int>(cs.iterations.size());
  sum.W_T_B.linear() =
      Eigen::Quaterniond(W_q_B[3], W_q_B[0], W_q_B[1], W_q_B[2]).normalized().toRotationMatrix();
  sum.W_T_B.translation() << W_p_B[0], W_p_B[1], W_p_B[2];
  sum.H_T_M.linear() =
      Eigen::Quaterniond(H_q_M[3], H_q_M[0], H_q_M[1], H_q_M[2]).normalized().toRotationMatrix();
  sum.H_T_M.translation() << H_p_M[0], H_p_M[1], H_p_M[2];

  // Observability: the singular values of the whitened Jacobian in the 12 tangent parameters
  // [theta_WB (3), p_WB (3), theta_HM (3), p_HM (3)]. A direction the data do not see is named
  // by the parameters it is made of; the covariance then is that of the rest.
  const char* names[12] = {"W_T_B rotation x",    "W_T_B rotation y",    "W_T_B rotation z",
                           "W_T_B translation x", "W_T_B translation y", "W_T_B translation z",
                           "H_T_M rotation x",    "H_T_M rotation y",    "H_T_M rotation z",
                           "H_T_M translation x", "H_T_M translation y", "H_T_M translation z"};
  // In radians and metres: one radian at 1 m is one metre.
  const Eigen::MatrixXd J = DenseJacobian(problem, {W_q_B, W_p_B, H_q_M, H_p_M});
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  int rank = 0;
  for (int k = 0; k < sv.size(); ++k) rank += sv[k] > 1e-6 * sv[0];
  for (int k = rank; k < sv.size(); ++k) {
    const Eigen::VectorXd v = svd.matrixV().col(k);
    std::string parts;
    for (int a = 0; a < 12; ++a) {
      if (std::abs(v[a]) > 0.3) parts += (parts.empty() ? "" : " with ") + std::string(names[a]);
    }
    sum.warnings.push_back("not determined by the data (held fixed in the covariance): " + parts);
  }
  // Covariance from ceres::Covariance, on the determined directions, in radians and metres.
  Eigen::MatrixXd Cs;
  if (!TangentCovariance(problem, {W_q_B, W_p_B, H_q_M, H_p_M}, &Cs)) {
    sum.warnings.push_back("the covariance could not be computed");
    Cs = Eigen::MatrixXd::Constant(12, 12, std::nan(""));
  }
  const Eigen::Matrix<double, 12, 12> Cr = Cs;
  const Eigen::Matrix<double, 12, 1> sd = Cr.diagonal().cwiseMax(0.0).cwiseSqrt();
  sum.sigma_W_T_B << sd.segment<3>(3), sd.segment<3>(0);
  sum.sigma_H_T_M << sd.segment<3>(9), sd.segment<3>(6);
  for (int a = 0; a < 12; ++a) {
    for (int b = 0; b < 12; ++b) {
      sum.correlation(a, b) = sd[a] > 0 && sd[b] > 0 ? Cr(a, b) / (sd[a] * sd[b]) : 0.0;
    }
  }
  for (int a = 0; a < 12; ++a) {
    const bool rot = (a % 6) < 3;
    if (sd[a] > (rot ? o.max_sigma_rad : o.max_sigma_m)) {
      sum.warnings.push_back(std::string("poorly determined: ") + names[a] + " (sigma " +
                             std::to_string(rot ? sd[a] * 180 / M_PI : sd[a] * 1e3) +
                             (rot ? " deg)" : " mm)"));
    }
  }
  sum.chain = p.chain;
  if (o.estimate_kinematics) {
    if (rank < 12) {
      sum.warnings.push_back(
          "kinematic corrections not estimated: the registration itself is "
          "not determined by these samples");
    } else {
      EstimateKinematics(p, o, W_q_B, W_p_B, H_q_M, H_p_M, &sum);
      const SerialChain corrected(sum.chain);
      for (size_t i = 0; i < p.samples.size(); ++i)
        B_T_H[i] = corrected.ForwardKinematics(p.samples[i].q);
    }
  }
  ResidualStatistics(p, B_T_H, o, &sum);
  return sum;
}

// The median norm of the whitened marker residuals of a registration, and how many there are.
std::pair<double, size_t> MedianWhitenedResidual(const CalibrationSession& p,
                                                 const RobotWorldHandEyeSummary& s) {
  const SerialChain chain(s.chain);
  const MarkerNoiseModel noise = NoiseModel(p);
  std::vector<double> norms;
  for (const CalibrationSample& x : p.samples) {
    const Pose W_T_M = s.W_T_B * chain.ForwardKinematics(x.q) * s.H_T_M;
    for (const MarkerObservation& m : x.markers) {
      if (!Usable(p, m)) continue;
      norms.push_back(
          (noise.Whitening(m.W_p) * (m.W_p - W_T_M * p.robot_markers.markers[m.marker])).norm());
    }
  }
  if (norms.empty()) return {0.0, 0};
  std::nth_element(norms.begin(), norms.begin() + static_cast<long>(norms.size() / 2), norms.end());
  return {norms[norms.size() / 2], norms.size()};
}

}  // namespace

constexpr double kMinNoiseScale = 1e-6;

RobotWorldHandEyeSummary SolveRobotWorldHandEye(const CalibrationSession& p,
                                                const RobotWorldHandEyeOptions& o) {
  ThrowUnlessValid(o, "RobotWorldHandEyeOptions");
  RobotWorldHandEyeSummary s = SolveAtKnownNoise(p, o);
  if (!o.scale_from_data) return s;
  CalibrationSession scaled = p;
  double k = 1.0;
  for (int it = 2; it <= 8; ++it) {
    // A 3-D Gaussian residual of per-axis sigma has a norm with median 1.5382 sigma; the fit
    // takes 12 of the 3 N residuals' degrees of freedom.
    const auto [median, n] = MedianWhitenedResidual(scaled, s);
    if (n <= 12 || !(median > 0.0)) break;
    const double dof = std::sqrt(3.0 * n / (3.0 * n - 12.0));
    // Exact data (a simulation without noise) leave rounding errors of 1e-16 m: a scale fitted
    // to them would make outliers of them. None is below a millionth of the session's noise.
    const double factor = std::max(dof * median / 1.5382, kMinNoiseScale / k);
    if (std::abs(factor - 1.0) < 0.02) break;
    k *= factor;
    scaled.ots.noise_lateral_m = k * p.ots.noise_lateral_m;
    scaled.ots.noise_along_m = k * p.ots.noise_along_m;
    s = SolveAtKnownNoise(scaled, o);
    s.noise_scale = k;
    s.scale_iterations = it;
  }
  return s;
}

}  // namespace mocomp::calib
