#include "../src/chain_covariance.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

namespace mocomp::calib {
namespace {

// The diagonal blocks of the inverse of a random block-tridiagonal information matrix (a chain
// of 7 states, each 15-dimensional) equal the dense inverse's, for the first count states.
TEST(ChainMarginalCovariances, EqualTheDenseInversesDiagonalBlocks) {
  constexpr int kStates = 7, kN = 15;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  // H = J^T J + I from a random chain Jacobian: each residual row block touches a state and its
  // successor, so H is block tridiagonal and positive definite.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2 * kN * kStates, kN * kStates);
  for (int k = 0; k < kStates; ++k) {
    for (int c = 0; c < (k + 1 < kStates ? 2 : 1) * kN; ++c) {
      for (int r = 0; r < 2 * kN; ++r) J(2 * kN * k + r, kN * k + c) = n(rng);
    }
  }
  const Eigen::MatrixXd H =
      J.transpose() * J + Eigen::MatrixXd::Identity(kN * kStates, kN * kStates);
  std::vector<Matrix15d> D(kStates), B(kStates, Matrix15d::Zero());
  for (int k = 0; k < kStates; ++k) {
    D[k] = H.block<kN, kN>(kN * k, kN * k);
    if (k + 1 < kStates) B[k] = H.block<kN, kN>(kN * k, kN * (k + 1));
  }
  const Eigen::MatrixXd P = H.ldlt().solve(Eigen::MatrixXd::Identity(H.rows(), H.cols()));
  for (size_t count : {size_t{1}, size_t{3}, size_t{kStates}, size_t{kStates + 2}}) {
    const std::vector<Matrix15d> S = ChainMarginalCovariances(D, B, count);
    ASSERT_EQ(S.size(), std::min<size_t>(count, kStates));
    for (size_t k = 0; k < S.size(); ++k) {
      const Matrix15d expected = P.block<kN, kN>(kN * k, kN * k);
      EXPECT_LT((S[k] - expected).norm(), 1e-10 * expected.norm()) << "state " << k;
    }
  }
  EXPECT_TRUE(ChainMarginalCovariances({}, {}, 3).empty());
}

}  // namespace
}  // namespace mocomp::calib
