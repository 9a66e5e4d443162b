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

Eigen::Matrix3d MarkerNoiseModel::Covariance(const Eigen::Vector3d& W_p) const {
  if (!has_cameras_) return sa2_ * Eigen::Matrix3d::Identity();
  Eigen::Vector3d u = W_p - W_camera_center_;
  const double n = u.norm();
  if (!(n > 1e-9)) return sa2_ * Eigen::Matrix3d::Identity();
  u /= n;
  return sl2_ * Eigen::Matrix3d::Identity() + (sa2_ - sl2_) * u * u.transpose();
}

Eigen::Matrix3d MarkerNoiseModel::Whitening(const Eigen::Vector3d& W_p) const {
  // Covariance = L L^T, so S = L^-1.
  const Eigen::LLT<Eigen::Matrix3d> llt(Covariance(W_p));
  return llt.matrixL().solve(Eigen::Matrix3d::Identity());
}

}  // namespace mocomp
