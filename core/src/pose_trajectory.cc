#include "mocomp/core/pose_trajectory.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp {

PoseTrajectory::PoseTrajectory(const Pose& constant) : t_s_{0.0}, poses_{constant} {}

PoseTrajectory::PoseTrajectory(std::vector<double> t_s, std::vector<Pose> poses)
    : t_s_(std::move(t_s)), poses_(std::move(poses)) {
  MOCOMP_THROW_UNLESS(!t_s_.empty() && t_s_.size() == poses_.size(),
                      "PoseTrajectory: one pose per time, at least one ("
                          << t_s_.size() << " times, " << poses_.size() << " poses)");
  for (size_t i = 0; i < t_s_.size(); ++i) {
    MOCOMP_THROW_UNLESS(std::isfinite(t_s_[i]) && (i == 0 || t_s_[i] > t_s_[i - 1]),
                        "PoseTrajectory: time " << i << " does not increase");
    const Eigen::Matrix3d& R = poses_[i].linear();
    MOCOMP_THROW_UNLESS(poses_[i].matrix().allFinite() &&
                            (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                            R.determinant() > 0.0,
                        "PoseTrajectory: pose " << i << " is not a finite rigid transform");
  }
}

Pose PoseTrajectory::At(double t) const {
  if (!(t > t_s_.front())) return poses_.front();  // also NaN
  if (t >= t_s_.back()) return poses_.back();
  const size_t i =
      static_cast<size_t>(std::upper_bound(t_s_.begin(), t_s_.end(), t) - t_s_.begin()) - 1;
  const double u = (t - t_s_[i]) / (t_s_[i + 1] - t_s_[i]);
  return poses_[i] * ExpSe3(u * LogSe3(Inverse(poses_[i]) * poses_[i + 1]));
}

}  // namespace mocomp
