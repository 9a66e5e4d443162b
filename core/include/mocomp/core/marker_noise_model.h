#ifndef MOCOMP_CORE_MARKER_NOISE_MODEL_H_
#define MOCOMP_CORE_MARKER_NOISE_MODEL_H_

#include <vector>

#include <Eigen/Core>

#include "mocomp/core/point_set_fit.h"

namespace mocomp {

// The noise of one triangulated marker position in W: sigma_lateral across the line of sight
// from the cameras' centre and sigma_along along it (stereo triangulation is worst in depth).
// Without camera centres the marker gets sigma_along in every direction.
class MarkerNoiseModel {
 public:
  MarkerNoiseModel() = default;
  MarkerNoiseModel(double sigma_lateral_m, double sigma_along_m,
                   const std::vector<Eigen::Vector3d>& W_cameras);

  // Covariance (m^2) of a marker seen at W_p.
  Eigen::Matrix3d Covariance(const Eigen::Vector3d& W_p) const { return Covariance(W_p, 1, 1); }
  // The same with its variances across and along the line of sight scaled by lateral_scale and
  // along_scale; without camera centres along_scale's in every direction.
  Eigen::Matrix3d Covariance(const Eigen::Vector3d& W_p, double lateral_scale,
                             double along_scale) const;
  // The unit vector from the cameras' mean centre to W_p in *W_u; false without camera centres
  // (or at the centre), where the noise is the same in every direction.
  bool LineOfSight(const Eigen::Vector3d& W_p, Eigen::Vector3d* W_u) const;
  // Whether camera centres were given, so that the noise has a line of sight.
  bool has_cameras() const { return has_cameras_; }
  // A whitening S of that covariance, S^T S = Covariance^-1 (1/m): S e is a residual in sigmas.
  Eigen::Matrix3d Whitening(const Eigen::Vector3d& W_p) const;

 private:
  double sl2_ = 1e-8, sa2_ = 9e-8;
  Eigen::Vector3d W_camera_center_ = Eigen::Vector3d::Zero();
  bool has_cameras_ = false;
};

// A marker counts as seen when its index names a marker of the body, its position is finite
// and its quality reaches quality_min. Shared by the filter and the smoother, so that both use
// the same markers.
inline bool IsUsableMarker(const MarkerObservation& o, int num_body_markers, double quality_min) {
  return o.marker >= 0 && o.marker < num_body_markers && o.W_p.allFinite() &&
         o.quality >= quality_min;
}

}  // namespace mocomp

#endif  // MOCOMP_CORE_MARKER_NOISE_MODEL_H_
