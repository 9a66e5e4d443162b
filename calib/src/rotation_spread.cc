#include "mocomp/calib/rotation_spread.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

RotationSpread MeasureRotationSpread(const std::vector<Pose>& all, const std::string& name,
                                     const RotationSpreadOptions& o) {
  RotationSpread s;
  std::vector<const Pose*> poses;
  const size_t n = all.size();
  const size_t keep = std::min(n, o.max_poses);
  for (size_t k = 0; k < keep; ++k) poses.push_back(&all[k * n / keep]);
  if (poses.size() < 2) {
    s.warnings.push_back(name + ": fewer than two poses, no rotation to calibrate from");
    return s;
  }
  std::vector<double> angles;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < poses.size(); ++i) {
    for (size_t j = i + 1; j < poses.size(); ++j) {
      const Eigen::Vector3d phi =
          LogSo3(poses[i]->linear().transpose() * poses[j]->linear());  // theta * a
      angles.push_back(phi.norm());
      M += phi * phi.transpose();
    }
  }
  M /= static_cast<double>(angles.size());
  s.max_angle_rad = *std::max_element(angles.begin(), angles.end());
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  s.median_angle_rad = angles[angles.size() / 2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  s.axis_excitation = eig.eigenvalues();
  s.weakest_axis = eig.eigenvectors().col(0);
  std::ostringstream w;
  w.precision(3);
  if (s.max_angle_rad < o.min_max_angle_rad) {
    w << name << ": the largest rotation between two poses is " << kDeg * s.max_angle_rad
      << " deg; rotations of 30 deg or more about different axes determine the result";
    s.warnings.push_back(w.str());
    return s;  // the axes of tiny rotations are noise
  }
  const double strongest = s.axis_excitation[2];
  if (strongest > 0.0 && s.axis_excitation[0] < o.min_excitation_ratio * strongest) {
    const Eigen::Vector3d a = s.weakest_axis.cwiseAbs();
    int k = 0;
    a.maxCoeff(&k);
    w << name << ": hardly any rotation about ";
    if (a[k] > 0.9) {
      w << "their own "
        << "xyz"[k] << " axis";
    } else {
      w << "the direction [" << s.weakest_axis.x() << ", " << s.weakest_axis.y() << ", "
        << s.weakest_axis.z() << "] of their own frame";
    }
    w << " (RMS " << kDeg * std::sqrt(std::max(0.0, s.axis_excitation[0])) << " deg against "
      << kDeg * std::sqrt(strongest)
      << " deg about the strongest direction): add poses turned about it";
    s.warnings.push_back(w.str());
  }
  return s;
}

}  // namespace mocomp::calib
