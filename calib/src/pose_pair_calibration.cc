#include "mocomp/calib/pose_pair_calibration.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <tuple>

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <Eigen/Eigenvalues>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "mocomp/calib/quaternion_manifold.h"
#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "tangent_covariance.h"

namespace mocomp::calib {
namespace {

// r = [ (Z B)^-1 A X translation / sigma_m ; its rotation vector / sigma_rad ].
struct PairResidual {
  PairResidual(const Pose& A, const Pose& B, double sm, double sr)
      : A_(A), B_(B), sm_(sm), sr_(sr) {}
  template <typename T>
  bool operator()(const T* qX, const T* pX, const T* qZ, const T* pZ, T* r) const {
    using M3 = Eigen::Matrix<T, 3, 3>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Eigen::Quaternion<T>> QX(qX), QZ(qZ);
    const Eigen::Map<const V3> PX(pX), PZ(pZ);
    const M3 RA = A_.linear().cast<T>(), RB = B_.linear().cast<T>();
    const V3 tA = A_.translation().cast<T>(), tB = B_.translation().cast<T>();
    // L = A X, Rt = Z B.
    const M3 RL = RA * QX.toRotationMatrix();
    const V3 tL = RA * PX + tA;
    const M3 RR = QZ.toRotationMatrix() * RB;
    const V3 tR = QZ * tB + PZ;
    const M3 D = RR.transpose() * RL;
    const V3 dt = RR.transpose() * (tL - tR);
    T aa[3];
    T Dcm[9];
    for (int c = 0; c < 3; ++c) {
      for (int rr = 0; rr < 3; ++rr) Dcm[c * 3 + rr] = D(rr, c);  // column major
    }
    ceres::RotationMatrixToAngleAxis(Dcm, aa);
    for (int k = 0; k < 3; ++k) {
      r[k] = dt[k] / T(sm_);
      r[3 + k] = aa[k] / T(sr_);
    }
    return true;
  }
  Pose A_, B_;
  double sm_, sr_;
};

cv::Mat ToCvR(const Eigen::Matrix3d& R) {
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = R(r, c);
  }
  return m;
}

}  // namespace

bool PosePairOptions::IsValid(std::string* why) const {
  const bool ok =
      huber_sigmas > 0 && outlier_sigmas > 0 && max_iterations > 0 && max_sigma_ratio > 1.0;
  if (!ok && why) {
    *why = "huber_sigmas, outlier_sigmas and max_iterations must be positive, max_sigma_ratio > 1";
  }
  return ok;
}

bool ClosedFormAxZb(const std::vector<Pose>& A, const std::vector<Pose>& B,
                    const std::string& method, Pose* X, Pose* Z) {
  MOCOMP_THROW_UNLESS(method == "shah" || method == "li",
                      "closed form: method shah or li expected, not '" << method << "'");
  // OpenCV: cTw * wTb = cTg * gTb, i.e. A = cTw, X = wTb, Z = cTg, B = gTb.
  std::vector<cv::Mat> RA, tA, RB, tB;
  for (size_t i = 0; i < A.size(); ++i) {
    RA.push_back(ToCvR(A[i].linear()));
    tA.push_back((cv::Mat_<double>(3, 1) << A[i].translation().x(), A[i].translation().y(),
                  A[i].translation().z()));
    RB.push_back(ToCvR(B[i].linear()));
    tB.push_back((cv::Mat_<double>(3, 1) << B[i].translation().x(), B[i].translation().y(),
                  B[i].translation().z()));
  }
  cv::Mat RX, tX, RZ, tZ;
  try {
    cv::calibrateRobotWorldHandEye(
        RA, tA, RB, tB, RX, tX, RZ, tZ,
        method == "shah" ? cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH : cv::CALIB_ROBOT_WORLD_HAND_EYE_LI);
  } catch (const cv::Exception&) {
    return false;
  }
  Eigen::Matrix3d R1, R2;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      R1(r, c) = RX.at<double>(r, c);
      R2(r, c) = RZ.at<double>(r, c);
    }
  }
  if (!R1.allFinite() || !R2.allFinite()) return false;
  *X = Pose::Identity();
  *Z = Pose::Identity();
  X->linear() = Eigen::Quaterniond(R1).normalized().toRotationMatrix();
  Z->linear() = Eigen::Quaterniond(R2).normalized().toRotationMatrix();
  for (int r = 0; r < 3; ++r) {
    X->translation()[r] = tX.at<double>(r);
    Z->translation()[r] = tZ.at<double>(r);
  }
  return X->matrix().allFinite() && Z->matrix().allFinite();
}

std::pair<double, double> AxZbResidualRms(const PosePairProblem& p, const Pose& X, const Pose& Z) {
  double st = 0.0, sr = 0.0;
  for (size_t i = 0; i < p.A.size(); ++i) {
    const PoseDistance d = Distance(Z * p.B[i], p.A[i] * X);
    st += d.translation_m * d.translation_m;
    sr += d.rotation_rad * d.rotation_rad;
  }
  const double n = static_cast<double>(std::max<size_t>(1, p.A.size()));
  return {std::sqrt(st / n), std::sqrt(sr / n)};
}

namespace {

TranslationObservability Observability(const Eigen::Matrix3d& C) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (C + C.transpose()));
  TranslationObservability t;
  t.weakest_direction = eig.eigenvectors().col(2);
  t.weakest_sigma_m = std::sqrt(std::max(eig.eigenvalues()[2], 0.0));
  t.across_sigma_m = std::sqrt(std::max(eig.eigenvalues()[1], 0.0));
  return t;
}

// C: the 12 x 12 covariance of [rX, pX, rZ, pZ].
double CorrelationConditionNumber(const Eigen::MatrixXd& C) {
  using Matrix12d = Eigen::Matrix<double, 12, 12>;
  using Vector12d = Eigen::Matrix<double, 12, 1>;
  const Vector12d d = Matrix12d(C).diagonal().cwiseMax(0.0).cwiseSqrt();
  if (!(d.minCoeff() > 0.0)) return std::numeric_limits<double>::infinity();
  const Matrix12d R = d.cwiseInverse().asDiagonal() * Matrix12d(C) * d.cwiseInverse().asDiagonal();
  const Vector12d lambda = Eigen::SelfAdjointEigenSolver<Matrix12d>(R).eigenvalues();
  return lambda[0] > 1e-12 * lambda[11] ? lambda[11] / lambda[0]
                                        : std::numeric_limits<double>::infinity();
}

std::string PoorlyDeterminedTranslation(const char* name, const char* frame,
                                        const TranslationObservability& t) {
  std::ostringstream w;
  w << std::fixed << std::setprecision(2) << name << "'s translation is poorly determined along ("
    << t.weakest_direction.x() << ", " << t.weakest_direction.y() << ", " << t.weakest_direction.z()
    << ") of " << frame << ": " << std::setprecision(1) << 1e3 * t.weakest_sigma_m
    << " mm 1-sigma against " << 1e3 * t.across_sigma_m
    << " mm across it; A poses that also turn about that axis (in that frame) determine it";
  return w.str();
}

// One solve with the problem's sigmas, from X and Z; with_covariance: the sigmas of X and Z.
PosePairSummary SolveAtScale(const PosePairProblem& p, const PosePairOptions& o, const Pose& X,
                             const Pose& Z, bool with_covariance = false) {
  PosePairSummary s;
  Eigen::Quaterniond qx(X.linear()), qz(Z.linear());
  double qX[4] = {qx.x(), qx.y(), qx.z(), qx.w()}, qZ[4] = {qz.x(), qz.y(), qz.z(), qz.w()};
  double pX[3] = {X.translation().x(), X.translation().y(), X.translation().z()};
  double pZ[3] = {Z.translation().x(), Z.translation().y(), Z.translation().z()};
  ceres::Problem problem;
  for (size_t i = 0; i < p.A.size(); ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PairResidual, 6, 4, 3, 4, 3>(
                                 new PairResidual(p.A[i], p.B[i], p.sigma_m, p.sigma_rad)),
                             new ceres::HuberLoss(o.huber_sigmas), qX, pX, qZ, pZ);
  }
  problem.SetManifold(qX, new QuaternionManifold);
  problem.SetManifold(qZ, new QuaternionManifold);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  // Tight: the time-offset search compares the cost of nearby problems.
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary cs;
  ceres::Solve(so, &problem, &cs);
  s.converged = cs.IsSolutionUsable() && cs.termination_type == ceres::CONVERGENCE;
  Eigen::MatrixXd C;
  if (with_covariance && o.covariance && s.converged &&
      TangentCovariance(problem, {qX, pX, qZ, pZ}, &C)) {
    // Tangent order [rX, pX, rZ, pZ]; the sigmas are [x, y, z, rx, ry, rz].
    for (int k = 0; k < 3; ++k) {
      s.sigma_X[k] = std::sqrt(C(3 + k, 3 + k));
      s.sigma_X[3 + k] = std::sqrt(C(k, k));
      s.sigma_Z[k] = std::sqrt(C(9 + k, 9 + k));
      s.sigma_Z[3 + k] = std::sqrt(C(6 + k, 6 + k));
    }
    s.X_translation = Observability(C.block<3, 3>(3, 3));
    s.Z_translation = Observability(C.block<3, 3>(9, 9));
    s.condition_number = CorrelationConditionNumber(C);
  }
  s.X.linear() = Eigen::Quaterniond(qX[3], qX[0], qX[1], qX[2]).normalized().toRotationMatrix();
  s.X.translation() << pX[0], pX[1], pX[2];
  s.Z.linear() = Eigen::Quaterniond(qZ[3], qZ[0], qZ[1], qZ[2]).normalized().toRotationMatrix();
  s.Z.translation() << pZ[0], pZ[1], pZ[2];
  double st = 0.0, sr = 0.0;
  for (size_t i = 0; i < p.A.size(); ++i) {
    const PoseDistance d = Distance(s.Z * p.B[i], p.A[i] * s.X);
    s.pair_translation_m.push_back(d.translation_m);
    s.pair_rotation_rad.push_back(d.rotation_rad);
    st += d.translation_m * d.translation_m;
    sr += d.rotation_rad * d.rotation_rad;
    const double white = std::hypot(d.translation_m / p.sigma_m, d.rotation_rad / p.sigma_rad);
    s.pair_normalised.push_back(white);
    if (white > o.outlier_sigmas) s.outliers.push_back(static_cast<int>(i));
  }
  s.rms_translation_m = std::sqrt(st / p.A.size());
  s.rms_rotation_rad = std::sqrt(sr / p.A.size());
  s.sigma_m = p.sigma_m;
  s.sigma_rad = p.sigma_rad;
  return s;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

PosePairSummary SolveAxZb(const PosePairProblem& p, const PosePairOptions& o) {
  ThrowUnlessValid(o, "PosePairOptions");
  MOCOMP_THROW_UNLESS(p.A.size() == p.B.size(),
                      "pose pairs: " << p.A.size() << " A and " << p.B.size() << " B poses");
  MOCOMP_THROW_UNLESS(p.A.size() >= 3, "pose pairs: 3 or more pairs are needed");
  for (size_t i = 0; i < p.A.size(); ++i) {
    MOCOMP_THROW_UNLESS(p.A[i].matrix().allFinite() && p.B[i].matrix().allFinite(),
                        "pose pairs: pair " << i << " is not finite");
  }
  MOCOMP_THROW_UNLESS(p.sigma_m > 0 && p.sigma_rad > 0, "pose pairs: sigmas must be positive");
  PosePairSummary s;
  Pose X = Pose::Identity(), Z = Pose::Identity();
  s.start = "fallback";
  if (o.opencv_start && ClosedFormAxZb(p.A, p.B, "shah", &X, &Z)) {
    s.start = "opencv-shah";
  } else {
    Z = p.A[0] * Inverse(p.B[0]);  // X = I
  }
  PosePairProblem scaled = p;
  const std::string start = s.start;
  for (int it = 1;; ++it) {
    s = SolveAtScale(scaled, o, X, Z, !o.scale_from_data || it == 8);
    s.start = start;
    s.scale_iterations = it;
    if (!o.scale_from_data || it == 8) break;
    // A 3-D Gaussian residual of per-axis sigma has a norm with median 1.5382 sigma.
    const double kNormMedian = 1.5382;
    // The fit takes 12 of the 6 N residuals' degrees of freedom: fitted residuals are smaller
    // than the noise by sqrt(1 - 12 / 6N) (without this the sigmas of X and Z covered 65.8 %
    // and 93.9 % of the errors at 30 pairs, not 68.3 and 95.4; 300 seeds).
    const double n6 = 6.0 * static_cast<double>(p.A.size());
    const double dof = std::sqrt(n6 / std::max(1.0, n6 - 12.0));
    const double sm = std::max(dof * Median(s.pair_translation_m) / kNormMedian, 1e-9);
    const double sr = std::max(dof * Median(s.pair_rotation_rad) / kNormMedian, 1e-9);
    const bool settled =
        std::abs(sm / scaled.sigma_m - 1.0) < 0.02 && std::abs(sr / scaled.sigma_rad - 1.0) < 0.02;
    scaled.sigma_m = sm;
    scaled.sigma_rad = sr;
    X = s.X;
    Z = s.Z;
    if (settled) {
      s = SolveAtScale(scaled, o, X, Z, true);  // the outliers judged at the settled scale
      s.start = start;
      s.scale_iterations = it + 1;
      break;
    }
  }
  s.a_spread = MeasureRotationSpread(p.A, "the A poses (--a-poses)");
  s.b_spread = MeasureRotationSpread(p.B, "the B poses (--b-poses)");
  for (const RotationSpread* r : {&s.a_spread, &s.b_spread}) {
    s.warnings.insert(s.warnings.end(), r->warnings.begin(), r->warnings.end());
  }
  for (const auto& [name, frame, obs] :
       {std::tuple<const char*, const char*, const TranslationObservability*>{
            "X", "the frame the A poses move (X's parent)", &s.X_translation},
        {"Z", "the A poses' base frame (Z's parent)", &s.Z_translation}}) {
    if (obs->weakest_sigma_m > o.max_sigma_ratio * obs->across_sigma_m) {
      s.warnings.push_back(PoorlyDeterminedTranslation(name, frame, *obs));
    }
  }
  return s;
}

}  // namespace mocomp::calib
