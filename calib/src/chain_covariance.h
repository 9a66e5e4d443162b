#ifndef MOCOMP_CALIB_SRC_CHAIN_COVARIANCE_H_
#define MOCOMP_CALIB_SRC_CHAIN_COVARIANCE_H_

// calib's own: marginal covariances of a chain of states (the smoother's window or batch).

#include <vector>

#include <Eigen/Core>

#include "mocomp/core/ots_imu_ekf.h"

namespace mocomp::calib {

// The marginal covariances (diagonal blocks of H^-1) of the first `count` states of a
// block-tridiagonal H (diagonal blocks D_k, B_k = H(k, k+1)), exactly: Schur complements from
// the chain's end, D'_N = D_N, D'_k = D_k - B_k D'_k+1^-1 B_k^T, then forwards S_0 = D'_0^-1,
// S_k = D'_k^-1 + G_k S_k-1 G_k^T with G_k = D'_k^-1 B_k-1^T. O(N + count): a window that
// needs only its leaving state's covariance pays one pass, not two.
std::vector<Matrix15d> ChainMarginalCovariances(std::vector<Matrix15d> D,
                                                const std::vector<Matrix15d>& B, size_t count);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_SRC_CHAIN_COVARIANCE_H_
