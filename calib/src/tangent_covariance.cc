#include "tangent_covariance.h"

namespace mocomp::calib {

bool TangentCovariance(ceres::Problem& problem, const std::vector<const double*>& blocks,
                       Eigen::MatrixXd* C) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  co.min_reciprocal_condition_number = 1e-12;
  co.apply_loss_function = false;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < blocks.size(); ++i) {
    for (size_t j = i; j < blocks.size(); ++j) pairs.emplace_back(blocks[i], blocks[j]);
  }
  if (!cov.Compute(pairs, &problem)) return false;
  std::vector<int> offset, size;
  int n = 0;
  for (const double* b : blocks) {
    offset.push_back(n);
    size.push_back(problem.ParameterBlockTangentSize(b));
    n += size.back();
  }
  C->setZero(n, n);
  for (size_t i = 0; i < blocks.size(); ++i) {
    for (size_t j = i; j < blocks.size(); ++j) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> B(size[i], size[j]);
      if (!cov.GetCovarianceBlockInTangentSpace(blocks[i], blocks[j], B.data())) return false;
      C->block(offset[i], offset[j], size[i], size[j]) = B;
      C->block(offset[j], offset[i], size[j], size[i]) = B.transpose();
    }
  }
  return true;
}

}  // namespace mocomp::calib
