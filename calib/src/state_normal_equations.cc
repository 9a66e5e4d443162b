#include "state_normal_equations.h"

#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace mocomp::calib {
namespace {

// One residual block's Jacobian, in the tangent spaces: each parameter block's row-major
// m x size piece and the column of H it goes to.
struct BlockJacobians {
  static constexpr int kMaxBlocks = 5, kMaxResiduals = 15, kMaxSize = 6;
  int m = 0, width = 0;
  size_t blocks = 0;
  int column[kMaxBlocks], size[kMaxBlocks];
  double J[kMaxBlocks][kMaxResiduals * kMaxSize];
  double r[kMaxResiduals];
};

// J^T J and J^T r with the block's whole Jacobian as one M x N matrix, fixed for the smoother's
// four factors: the window's covariance pass runs this for every residual of the window at
// every step, and the blocks are too small for Eigen's GEMM (dynamic sizes cost the pass a third
// of its time). M = N = Eigen::Dynamic serves any other block, up to BlockJacobians' bounds.
template <int M, int N>
void Accumulate(const BlockJacobians& b, Matrix30d* H, Vector30d* g) {
  constexpr int kMaxM = M == Eigen::Dynamic ? BlockJacobians::kMaxResiduals : M;
  constexpr int kMaxN = N == Eigen::Dynamic ? 30 : N;
  Eigen::Matrix<double, M, N, Eigen::ColMajor, kMaxM, kMaxN> J(b.m, b.width);
  for (size_t i = 0, c = 0; i < b.blocks; c += b.size[i++]) {
    for (int row = 0; row < J.rows(); ++row) {  // a constant for the fixed sizes
      for (int k = 0; k < b.size[i]; ++k) J(row, c + k) = b.J[i][row * b.size[i] + k];
    }
  }
  const Eigen::Matrix<double, N, N, Eigen::ColMajor, kMaxN, kMaxN> JtJ =
      J.transpose().lazyProduct(J);
  const Eigen::Matrix<double, N, 1, Eigen::ColMajor, kMaxN, 1> Jtr =
      J.transpose().lazyProduct(Eigen::Map<const Eigen::Matrix<double, M, 1>>(b.r, b.m));
  for (size_t i = 0, ci = 0; i < b.blocks; ci += b.size[i++]) {
    g->segment(b.column[i], b.size[i]) += Jtr.segment(ci, b.size[i]);
    for (size_t k = 0, ck = 0; k < b.blocks; ck += b.size[k++]) {
      H->block(b.column[i], b.column[k], b.size[i], b.size[k]) +=
          JtJ.block(ci, ck, b.size[i], b.size[k]);
    }
  }
}

}  // namespace

void AddNormalEquations(const ceres::Problem& problem, ceres::ResidualBlockId id,
                        const SmootherStateBlocks& a, const SmootherStateBlocks* b, Matrix30d* H,
                        Vector30d* g) {
  // Column and tangent size of each block: a residual block touches only a and b.
  auto column = [&](const double* p) -> std::pair<int, int> {
    if (p == a.pose) return {0, 6};
    if (p == a.velocity) return {6, 3};
    if (p == a.bias) return {9, 6};
    if (b && p == b->pose) return {15, 6};
    if (b && p == b->velocity) return {21, 3};
    return {24, 6};
  };
  std::vector<double*> params;
  params.reserve(BlockJacobians::kMaxBlocks);
  problem.GetParameterBlocksForResidualBlock(id, &params);
  BlockJacobians J;
  J.m = problem.GetCostFunctionForResidualBlock(id)->num_residuals();
  J.blocks = params.size();
  if (J.blocks > BlockJacobians::kMaxBlocks || J.m > BlockJacobians::kMaxResiduals) {
    throw std::logic_error("AddNormalEquations: a residual block larger than the smoother's");
  }
  double* jac[BlockJacobians::kMaxBlocks];
  for (size_t i = 0; i < J.blocks; ++i) {
    std::tie(J.column[i], J.size[i]) = column(params[i]);
    J.width += J.size[i];
    jac[i] = J.J[i];
  }
  double cost;
  if (!problem.EvaluateResidualBlock(id, true, &cost, J.r, jac)) return;
  // The smoother's four factors: marker, bias walk, IMU, state prior.
  if (J.m == 3 && J.width == 6) return Accumulate<3, 6>(J, H, g);
  if (J.m == 6 && J.width == 12) return Accumulate<6, 12>(J, H, g);
  if (J.m == 9 && J.width == 24) return Accumulate<9, 24>(J, H, g);
  if (J.m == 15 && J.width == 15) return Accumulate<15, 15>(J, H, g);
  Accumulate<Eigen::Dynamic, Eigen::Dynamic>(J, H, g);
}

}  // namespace mocomp::calib
