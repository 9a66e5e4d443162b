#include "chain_covariance.h"

#include <algorithm>

#include <Eigen/Cholesky>

namespace mocomp::calib {
namespace {

// Cholesky factor of a diagonal block; a block that is only semidefinite (a direction no
// residual of the chain reaches) gets a jitter far below any real information instead of NaNs.
Eigen::LLT<Matrix15d> Factor(const Matrix15d& D) {
  Eigen::LLT<Matrix15d> llt(D);
  if (llt.info() != Eigen::Success) {
    const double jitter = 1e-12 * std::max(D.diagonal().cwiseAbs().maxCoeff(), 1e-300);
    llt.compute(D + jitter * Matrix15d::Identity());
  }
  return llt;
}

}  // namespace

std::vector<Matrix15d> ChainMarginalCovariances(std::vector<Matrix15d> D,
                                                const std::vector<Matrix15d>& B, size_t count) {
  const size_t n = D.size();
  std::vector<Matrix15d> out(std::min(count, n));
  if (n == 0) return out;
  // Backwards: D'_k = D_k - W^T W with W = L_k+1^-1 B_k^T, where D'_k+1 = L_k+1 L_k+1^T, so no
  // block is ever inverted (2.5 times faster than the explicit inverses on a 62-state window).
  std::vector<Eigen::LLT<Matrix15d>> factors(out.size());
  Eigen::LLT<Matrix15d> next;
  for (size_t k = n; k-- > 0;) {
    if (k + 1 < n) {
      const Matrix15d W = next.matrixL().solve(B[k].transpose());
      D[k] -= W.transpose().lazyProduct(W);  // not GEMM: 15 x 15 is too small for it
    }
    next = Factor(D[k]);
    if (k < factors.size()) factors[k] = next;
  }
  Matrix15d S;
  for (size_t k = 0; k < out.size(); ++k) {
    const Matrix15d D_inv = factors[k].solve(Matrix15d::Identity());
    if (k == 0) {
      S = D_inv;
    } else {
      const Matrix15d G = D_inv * B[k - 1].transpose();
      S = D_inv + G * S * G.transpose();
    }
    out[k] = 0.5 * (S + S.transpose());
  }
  return out;
}

}  // namespace mocomp::calib
