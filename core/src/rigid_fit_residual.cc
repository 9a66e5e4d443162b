#include "mocomp/core/rigid_fit_residual.h"

#include <algorithm>
#include <array>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "mocomp/core/se3.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp {

MarkerFitResidual RigidFitResidual(const MarkerBody& body, const MarkerObservation* markers,
                                   int n, double quality_min, const MarkerNoiseModel& noise,
                                   double lateral_scale, double along_scale) {
  MarkerFitResidual out;
  if (n < 3 || n > OtsFrame::kMaxMarkers) return out;
  const PointSetFitResult fit = FitPointSet(body, markers, n, quality_min);
  if (!fit.ok) return out;
  // J_e_xi = [-I, [p]x] for W_T_O perturbed on the left by xi = [dt; dtheta], W = R^-1: at the
  // weighted optimum the residual is r = e + J xi, xi = -A^-1 b, and its covariance
  // R - J A^-1 J^T.
  std::array<Eigen::Matrix<double, 3, 6>, OtsFrame::kMaxMarkers> J;
  std::array<Eigen::Vector3d, OtsFrame::kMaxMarkers> e;
  std::array<Eigen::Matrix3d, OtsFrame::kMaxMarkers> R, W;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d W_p_rot = fit.W_T_body.rotation() * body.markers[markers[i].marker];
    e[i] = markers[i].W_p - (W_p_rot + fit.W_T_body.translation());
    R[i] = noise.Covariance(markers[i].W_p, lateral_scale, along_scale);
    W[i] = R[i].inverse();
    J[i] << -Eigen::Matrix3d::Identity(), Hat(W_p_rot);
    A.noalias() += J[i].transpose() * W[i] * J[i];
    b.noalias() += J[i].transpose() * (W[i] * e[i]);
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
  const Eigen::Matrix<double, 6, 1> xi = -ldlt.solve(b);
  std::array<Eigen::Vector3d, OtsFrame::kMaxMarkers> r;
  double chi2 = 0.0;
  for (int i = 0; i < n; ++i) {
    r[i] = e[i] + J[i] * xi;
    chi2 += r[i].dot(W[i] * r[i]);
  }
  const double dof = 3.0 * n - 6.0;
  const MarkerFitResidual whole{std::max(0.0, chi2), dof, std::max(0.0, chi2), dof};
  // Without cameras (the recordings' converters give none) there is no line of sight to split
  // along, and no need for A^-1.
  if (!noise.has_cameras()) return whole;
  const Eigen::Matrix<double, 6, 6> A_inv = ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
  double chi2_along = 0.0, dof_along = 0.0;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d u;
    if (!noise.LineOfSight(markers[i].W_p, &u)) return whole;  // a marker at the cameras' centre
    // Along u the weight is u u^T / (u^T R u) (R's eigenvector), across it the rest of W; each
    // part's expectation is its rank less what the fit's six parameters take of it.
    const double along_variance = u.dot(R[i] * u);
    const double along = u.dot(r[i]);
    chi2_along += along * along / along_variance;
    dof_along += 1.0 - (J[i] * A_inv * J[i].transpose()).cwiseProduct(u * u.transpose()).sum() /
                           along_variance;
  }
  return {std::max(0.0, chi2 - chi2_along), dof - dof_along, chi2_along, dof_along};
}

}  // namespace mocomp
