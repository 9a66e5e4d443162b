#ifndef MOCOMP_CALIB_SRC_CHAIN_COVARIANCE_H_
#define MOCOMP_CALIB_SRC_CHAIN_COVARIANCE_H_

// calib's own: marginal covariances of a chain of states (the smoother's window or batch).

#include <vector>

#include <Eigen/Core>

#include "mocomp/core/ots_imu_ekf.h"

namespace mocomp::calib {

// The marginal covariances (diagonal blocks of H^-1) of the first `count` states of a
// block-tridiagonal H, exactly in O(N): forward Schur complements
// D'_k = D_k - B_k-1^T D'_k-1^-1 B_k-1, then backwards S_N = D'_N^-1,
// S_k = D'_k^-1 + G_k S_k+1 G_k^T with G_k = D'_k^-1 B_k.
std::vector<Matrix15d> ChainMarginalCovariances(std::vector<Matrix15d> D,
                                                const std::vector<Matrix15d>& B, size_t count);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_SRC_CHAIN_COVARIANCE_H_
