#ifndef MOCOMP_CALIB_SRC_STATE_NORMAL_EQUATIONS_H_
#define MOCOMP_CALIB_SRC_STATE_NORMAL_EQUATIONS_H_

// calib's own: the smoother's normal equations, one residual block at a time (the window's
// marginalisation and its covariance pass).

#include <ceres/ceres.h>
#include <Eigen/Core>

#include "mocomp/calib/smoother_factors.h"

namespace mocomp::calib {

using Matrix30d = Eigen::Matrix<double, 30, 30>;
using Vector30d = Eigen::Matrix<double, 30, 1>;

// Adds J^T J and J^T r of one residual block (robustified, in the tangent spaces) to the normal
// equations of the states a (columns 0-14: pose [dp, dtheta], velocity, bias) and b (15-29;
// nullptr when the block touches a only).
void AddNormalEquations(const ceres::Problem& problem, ceres::ResidualBlockId id,
                        const SmootherStateBlocks& a, const SmootherStateBlocks* b, Matrix30d* H,
                        Vector30d* g);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_SRC_STATE_NORMAL_EQUATIONS_H_
