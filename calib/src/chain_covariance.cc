#include "chain_covariance.h"

#include <Eigen/Cholesky>

namespace mocomp::calib {

std::vector<Matrix15d> ChainMarginalCovariances(std::vector<Matrix15d> D,
                                                const std::vector<Matrix15d>& B, size_t count) {
  const size_t n = D.size();
  std::vector<Matrix15d> out(std::min(count, n));
  if (n == 0) return out;
  std::vector<Matrix15d> D_inv(n);
  for (size_t k = 0; k < n; ++k) {
    if (k > 0) D[k] -= B[k - 1].transpose() * D_inv[k - 1] * B[k - 1];
    D_inv[k] = D[k].ldlt().solve(Matrix15d::Identity());
  }
  Matrix15d S = D_inv[n - 1];
  for (size_t k = n; k-- > 0;) {
    if (k + 1 < n) {
      const Matrix15d G = D_inv[k] * B[k];
      S = D_inv[k] + G * S * G.transpose();
    }
    if (k < out.size()) out[k] = 0.5 * (S + S.transpose());
  }
  return out;
}

}  // namespace mocomp::calib
