#include "chain_covariance.h"

#include <Eigen/Cholesky>

namespace mocomp::calib {

std::vector<Matrix15d> ChainMarginalCovariances(std::vector<Matrix15d> D,
                                                const std::vector<Matrix15d>& B, size_t count) {
  const size_t n = D.size();
  std::vector<Matrix15d> out(std::min(count, n));
  if (n == 0) return out;
  std::vector<Matrix15d> D_inv(n);
  for (size_t k = n; k-- > 0;) {
    if (k + 1 < n) D[k] -= B[k] * D_inv[k + 1] * B[k].transpose();
    D_inv[k] = D[k].ldlt().solve(Matrix15d::Identity());
  }
  Matrix15d S = D_inv[0];
  for (size_t k = 0; k < out.size(); ++k) {
    if (k > 0) {
      const Matrix15d G = D_inv[k] * B[k - 1].transpose();
      S = D_inv[k] + G * S * G.transpose();
    }
    out[k] = 0.5 * (S + S.transpose());
  }
  return out;
}

}  // namespace mocomp::calib
