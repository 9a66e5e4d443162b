#ifndef MOCOMP_CALIB_SRC_TANGENT_COVARIANCE_H_
#define MOCOMP_CALIB_SRC_TANGENT_COVARIANCE_H_

// calib's own: the covariance of a solved Ceres problem's blocks, shared by the calibrations.

#include <vector>

#include <ceres/ceres.h>
#include <Eigen/Core>

namespace mocomp::calib {

// The covariance of the blocks' tangent parameters from ceres::Covariance (dense SVD: directions
// the data do not determine are dropped, not inverted), in the units of the tangents (radians
// for a QuaternionManifold, metres); false when Ceres cannot compute it.
bool TangentCovariance(ceres::Problem& problem, const std::vector<const double*>& blocks,
                       Eigen::MatrixXd* C);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_SRC_TANGENT_COVARIANCE_H_
