#ifndef MOCOMP_CORE_POSE_TRAJECTORY_H_
#define MOCOMP_CORE_POSE_TRAJECTORY_H_

#include <vector>

#include "mocomp/core/frames.h"

namespace mocomp {

// A pose over time through waypoints, for a desired relative pose that is not constant (a
// virtual tool that approaches the target, then backs off). Between two waypoints the pose
// moves along the geodesic at constant twist,
//   T(t) = T_i * Exp(u * Log(T_i^-1 * T_{i+1})),   u = (t - t_i) / (t_{i+1} - t_i),
// and it holds the first pose before the first waypoint and the last after the last.
class PoseTrajectory {
 public:
  // A constant pose.
  explicit PoseTrajectory(const Pose& constant = Pose::Identity());
  // Throws std::invalid_argument unless the times increase strictly, the poses are finite
  // rigid transforms and there is one pose per time (at least one).
  PoseTrajectory(std::vector<double> t_s, std::vector<Pose> poses);

  // The pose at t_s. Does not allocate or throw.
  Pose At(double t_s) const;

  const std::vector<double>& times_s() const { return t_s_; }
  const std::vector<Pose>& poses() const { return poses_; }

 private:
  std::vector<double> t_s_;
  std::vector<Pose> poses_;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_POSE_TRAJECTORY_H_
