#ifndef MOCOMP_CALIB_ROTATION_SPREAD_H_
#define MOCOMP_CALIB_ROTATION_SPREAD_H_

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"

namespace mocomp::calib {

// How well a set of poses excites rotation, for A_i X = Z B_i and hand-eye calibration in
// general: the unknowns are observable only through the relative rotations T_i^-1 T_j, and only
// when these turn about at least two different axes by tens of degrees (OpenCV's most reported
// failure: small rotations, or all about one axis).
struct RotationSpread {
  double max_angle_rad = 0.0;     // the largest relative rotation of two poses
  double median_angle_rad = 0.0;  // over all pairs of poses
  // Eigenvalues (ascending, rad^2 per pair) of the mean of theta^2 a a^T over the pairs of
  // poses (a: the unit axis in the poses' own frame, theta: the angle), and the eigenvector of
  // the smallest: the direction about which the poses hardly turn.
  Eigen::Vector3d axis_excitation = Eigen::Vector3d::Zero();
  Eigen::Vector3d weakest_axis = Eigen::Vector3d::UnitZ();
  // A sentence per problem, naming the missing motion; empty when the rotations are good.
  std::vector<std::string> warnings;

  // In deg, with the RMS angles about the weakest and the strongest axis (the warnings go with
  // the calibration's own).
  template <class Archive>
  void Serialize(Archive* a) {
    double weakest_rms_rad = std::sqrt(std::max(0.0, axis_excitation[0]));
    double strongest_rms_rad = std::sqrt(std::max(0.0, axis_excitation[2]));
    a->Visit("max_relative_deg", &max_angle_rad, kDegPerRad);
    a->Visit("median_relative_deg", &median_angle_rad, kDegPerRad);
    a->Visit("weakest_axis", &weakest_axis);
    a->Visit("weakest_rms_deg", &weakest_rms_rad, kDegPerRad);
    a->Visit("strongest_rms_deg", &strongest_rms_rad, kDegPerRad);
  }
};

struct RotationSpreadOptions {
  double min_max_angle_rad = 20.0 * M_PI / 180.0;  // warn when no two poses differ by more
  // Warn when the weakest direction's excitation is below this share of the strongest's
  // (0.02: an RMS angle about it under a seventh of the strongest).
  double min_excitation_ratio = 0.02;
  size_t max_poses = 400;  // more are subsampled evenly (the pairs grow as n^2)
};

// The relative rotations of all pairs of `poses` (T_i^-1 T_j: in the moving frame's own axes).
// `name` names the poses in the warnings ("the B poses (--b-poses)"). Fewer than 2 poses: no
// rotation at all, one warning.
RotationSpread MeasureRotationSpread(const std::vector<Pose>& poses, const std::string& name,
                                     const RotationSpreadOptions& options = {});

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_ROTATION_SPREAD_H_
