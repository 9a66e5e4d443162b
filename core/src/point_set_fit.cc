#include "mocomp/core/point_set_fit.h"

#include <cmath>

#include <Eigen/SVD>

namespace mocomp {
namespace {

bool Usable(const MarkerBody& body, const MarkerObservation& o, double quality_min) {
  return o.marker >= 0 && o.marker < static_cast<int>(body.markers.size()) &&
         o.W_p.allFinite() && o.quality >= quality_min;
}

}  // namespace

PointSetFitResult FitPointSet(const MarkerBody& body, const MarkerObservation* obs, int n,
                              double quality_min) {
  PointSetFitResult r;
  Eigen::Vector3d c_body = Eigen::Vector3d::Zero(), c_world = Eigen::Vector3d::Zero();
  int used = 0;
  for (int i = 0; i < n; ++i) {
    if (!Usable(body, obs[i], quality_min)) continue;
    c_body += body.markers[obs[i].marker];
    c_world += obs[i].W_p;
    ++used;
  }
  r.num_used = used;
  if (used < 3) return r;
  c_body /= used;
  c_world /= used;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    if (!Usable(body, obs[i], quality_min)) continue;
    H += (body.markers[obs[i].marker] - c_body) * (obs[i].W_p - c_world).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Collinear (or coincident) markers leave the rotation about their line undetermined.
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(1) > 1e-12 * std::max(1.0, s(0)))) return r;
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  r.W_T_body.linear() = R;
  r.W_T_body.translation() = c_world - R * c_body;
  double sq = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!Usable(body, obs[i], quality_min)) continue;
    sq += (r.W_T_body * body.markers[obs[i].marker] - obs[i].W_p).squaredNorm();
  }
  r.rms_residual_m = std::sqrt(sq / used);
  r.ok = true;
  return r;
}

}  // namespace mocomp
