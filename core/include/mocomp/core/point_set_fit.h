#ifndef MOCOMP_CORE_POINT_SET_FIT_H_
#define MOCOMP_CORE_POINT_SET_FIT_H_

#include <vector>

#include <Eigen/Core>

#include "mocomp/core/frames.h"

namespace mocomp {

// The marker geometry of a rigid body: marker positions in the body's own frame (m).
struct MarkerBody {
  std::vector<Eigen::Vector3d> markers;
};

// One seen marker: its index in the body and its measured position in W (m).
struct MarkerObservation {
  int marker = 0;
  Eigen::Vector3d W_p = Eigen::Vector3d::Zero();
  double quality = 1.0;
};

struct PointSetFitResult {
  bool ok = false;
  int num_used = 0;
  double rms_residual_m = 0.0;
  Pose W_T_body = Pose::Identity();
};

// Least-squares rigid fit (Kabsch/Horn with the SVD of the 3x3 cross-covariance) of a body's
// marker geometry to its observed positions. Markers whose index is out of range, whose
// position is not finite or whose quality is below quality_min are skipped. Needs 3 or more
// usable, non-collinear markers, else ok = false. Does not allocate.
PointSetFitResult FitPointSet(const MarkerBody& body, const MarkerObservation* observations,
                              int num_observations, double quality_min = 0.0);

}  // namespace mocomp

#endif  // MOCOMP_CORE_POINT_SET_FIT_H_
