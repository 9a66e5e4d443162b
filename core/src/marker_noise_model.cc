#include "mocomp/core/marker_noise_model.h"

#include <Eigen/Cholesky>

namespace mocomp {

MarkerNoiseModel::MarkerNoiseModel(double sigma_lateral_m, double sigma_along_m,
                                   const std::vector<Eigen::Vector3d>& W_cameras)
    : sl2_(sigma_lateral_m * sigma_lateral_m), sa2_(sigma_along_m * sigma_along_m) {
  if (W_cameras.empty()) return;
  for (const auto& c : W_cameras) W_camera_center_ += c;
  W_camera_center_ /= static_cast<double>(W_cameras.size());
  has_cameras_ = true;
}

bool MarkerNoiseModel::LineOfSight(const Eigen::Vector3d& W_p, Eigen::Vector3d* W_u) const {
  if (!has_cameras_) return false;
  const Eigen::Vector3d d = W_p - W_camera_center_;
  const double n = d.norm();
  if (!(n > 1e-9)) return false;
  *W_u = d / n;
  return true;
}

Eigen::Matrix3d MarkerNoiseModel::Covariance(const Eigen::Vector3d& W_p, double lateral_scale,
                                             double along_scale) const {
  Eigen::Vector3d u;
  if (!LineOfSight(W_p, &u)) return along_scale * sa2_ * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d uu = u * u.transpose();
  return lateral_scale * sl2_ * (Eigen::Matrix3d::Identity() - uu) + along_scale * sa2_ * uu;
}

Eigen::Matrix3d MarkerNoiseModel::Whitening(const Eigen::Vector3d& W_p) const {
  // Covariance = L L^T, so S = L^-1.
  const Eigen::LLT<Eigen::Matrix3d> llt(Covariance(W_p));
  return llt.matrixL().solve(Eigen::Matrix3d::Identity());
}

}  // namespace mocomp
