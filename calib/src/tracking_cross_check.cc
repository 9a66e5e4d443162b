#include "mocomp/calib/tracking_cross_check.h"

#include <algorithm>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {

bool CrossCheckOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(startup_s >= 0.0)) return fail("startup_s must be >= 0");
  if (!(probability > 0.5 && probability < 1.0)) return fail("probability must be in (0.5, 1)");
  if (!(max_disagreeing_fraction > 0.0 && max_disagreeing_fraction < 1.0 &&
        max_gated_fraction > 0.0 && max_gated_fraction < 1.0)) {
    return fail("max_disagreeing_fraction and max_gated_fraction must be in (0, 1)");
  }
  return true;
}

namespace {

// The covariance of filter minus smoother on the same data, P_f - P_s (their errors are
// correlated: the smoother's is the filter's plus independent information). Its eigenvalues
// relative to P_f are clamped to [0.1, 1], so that small model differences between the two
// cannot make it singular. Without a smoother covariance: P_f.
Matrix6d DifferenceCovariance(const Matrix6d& P_f, const Matrix6d& P_s) {
  if (!P_s.allFinite()) return P_f;
  const Eigen::LLT<Matrix6d> llt(P_f);
  if (llt.info() != Eigen::Success) return P_f + P_s;
  const Matrix6d L = llt.matrixL();
  const Matrix6d L_inv = L.triangularView<Eigen::Lower>().solve(Matrix6d::Identity());
  const Matrix6d M = L_inv * (P_f - P_s) * L_inv.transpose();  // I - L^-1 P_s L^-T
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (M + M.transpose()));
  const Vector6d lambda = eig.eigenvalues().cwiseMax(0.1).cwiseMin(1.0);
  return L * eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose() *
         L.transpose();
}

}  // namespace

CrossCheckResult CrossCheckEkf(const TrackingEstimate& ekf, const SmootherResult& smoother,
                               const Pose& O_T_U, const CrossCheckOptions& options) {
  ThrowUnlessValid(options, "CrossCheckOptions");
  MOCOMP_THROW_UNLESS(!ekf.t_s.empty() && ekf.P_pose.size() == ekf.t_s.size(),
                      "cross-check: the EKF estimate is empty or has no covariance");
  CrossCheckResult r;
  // Three tests per state (the whole pose, its position, its orientation: an error in one part
  // is not diluted by the other), each at a third of the false-alarm probability.
  const double p_each = 1.0 - (1.0 - options.probability) / 3.0;
  r.threshold = ChiSquareQuantile(p_each, 6);
  const double threshold3 = ChiSquareQuantile(p_each, 3);
  const double t0 = ekf.t_s.front() + options.startup_s;
  double sum_p2 = 0.0, sum_r2 = 0.0, sum_nd2 = 0.0, sum_nd2_p = 0.0, sum_nd2_r = 0.0;
  int64_t disagree = 0;
  for (size_t k = 0; k < smoother.states.size(); ++k) {
    const SmoothedState& s = smoother.states[k];
    if (s.t_s < t0 || s.t_s > ekf.t_s.back()) continue;
    const size_t i = static_cast<size_t>(std::upper_bound(ekf.t_s.begin(), ekf.t_s.end(), s.t_s) -
                                         ekf.t_s.begin());
    if (i == 0 || i >= ekf.t_s.size()) continue;
    const double dt = ekf.t_s[i] - ekf.t_s[i - 1];
    const double a = dt > 0.0 ? (s.t_s - ekf.t_s[i - 1]) / dt : 1.0;
    const Pose W_T_O_ekf = Interpolate(ekf.W_T_O[i - 1], ekf.W_T_O[i], a);
    const Pose W_T_U_ekf = W_T_O_ekf * O_T_U;
    const Eigen::Matrix3d R_s = s.x.W_q_U.toRotationMatrix();
    Vector6d d;
    d.head<3>() = W_T_U_ekf.translation() - s.x.W_p_U;
    d.tail<3>() = LogSo3(R_s.transpose() * W_T_U_ekf.linear());
    const Matrix6d P = DifferenceCovariance(ekf.P_pose[i - 1], s.P_pose);
    const double nd2 = d.dot(P.ldlt().solve(d));
    const Eigen::Vector3d dp = d.head<3>(), dr = d.tail<3>();
    const double nd2_p = dp.dot(P.topLeftCorner<3, 3>().ldlt().solve(dp));
    const double nd2_r = dr.dot(P.bottomRightCorner<3, 3>().ldlt().solve(dr));
    sum_nd2_p += nd2_p;
    sum_nd2_r += nd2_r;
    r.t_s.push_back(s.t_s);
    r.nd2.push_back(nd2);
    sum_nd2 += nd2;
    // The target pose's difference, for the figures in mm and deg.
    const PoseDistance e = Distance(W_T_O_ekf, ImuPose(s.x) * Inverse(O_T_U));
    sum_p2 += e.translation_m * e.translation_m;
    sum_r2 += e.rotation_rad * e.rotation_rad;
    r.difference.max_m = std::max(r.difference.max_m, e.translation_m);
    r.difference.max_rad = std::max(r.difference.max_rad, e.rotation_rad);
    ++r.difference.n;
    if (nd2 > r.threshold || nd2_p > threshold3 || nd2_r > threshold3) {
      ++disagree;
      if (!r.disagreeing_intervals.empty() && s.t_s - r.disagreeing_intervals.back().second < 0.1) {
        r.disagreeing_intervals.back().second = s.t_s;
      } else {
        r.disagreeing_intervals.emplace_back(s.t_s, s.t_s);
      }
    }
  }
  const int64_t n = r.difference.n;
  MOCOMP_THROW_UNLESS(n > 0,
                      "cross-check: the EKF and the smoother have no time in common "
                      "(after the start-up of "
                          << options.startup_s << " s)");
  r.difference.rms_m = std::sqrt(sum_p2 / n);
  r.difference.rms_rad = std::sqrt(sum_r2 / n);
  r.nd2_mean = sum_nd2 / n;
  r.nd2_position_mean = sum_nd2_p / n;
  r.nd2_orientation_mean = sum_nd2_r / n;
  r.disagreeing_fraction = static_cast<double>(disagree) / n;
  auto fraction = [](int64_t part, int64_t rest) {
    return part + rest > 0 ? static_cast<double>(part) / static_cast<double>(part + rest) : 0.0;
  };
  r.ekf_gated_fraction = fraction(ekf.counters.markers_gated, ekf.counters.markers_used);
  r.smoother_gated_fraction =
      fraction(smoother.summary.markers_gated, smoother.summary.markers_used);
  const bool differs = r.disagreeing_fraction > options.max_disagreeing_fraction;
  const bool gates = r.ekf_gated_fraction > options.max_gated_fraction &&
                     r.smoother_gated_fraction <= options.max_gated_fraction;
  r.flagged = differs || gates;
  std::ostringstream m;
  m << std::fixed << std::setprecision(1) << 100.0 * r.disagreeing_fraction
    << " % of the states differ by more than the " << 100.0 * options.probability
    << " % bound of their difference's covariance (mean " << std::setprecision(2) << r.nd2_mean
    << ", expected about 6; position " << r.nd2_position_mean << ", orientation "
    << r.nd2_orientation_mean << ", about 3 each); the EKF gated " << 100.0 * r.ekf_gated_fraction
    << " % of its markers, the smoother " << 100.0 * r.smoother_gated_fraction << " %";
  if (r.flagged) {
    m << ": the EKF DISAGREES with the smoother "
      << (differs ? "beyond its covariance" : "on which markers fit")
      << " (check its noise parameters, the marker geometry, O_T_U and the latency)";
  } else {
    m << ": consistent";
  }
  r.message = m.str();
  return r;
}

}  // namespace mocomp::calib
