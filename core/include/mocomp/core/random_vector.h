#ifndef MOCOMP_CORE_RANDOM_VECTOR_H_
#define MOCOMP_CORE_RANDOM_VECTOR_H_

#include <Eigen/Core>

namespace mocomp {

// N draws of `dist` as a vector, in a fixed order: the last coordinate first. A vector built as
// Eigen::Vector3d(d(rng), d(rng), d(rng)) leaves the order of the draws to the compiler (GCC
// evaluates the arguments last to first, clang first to last), so one seed gave one noise
// realisation under GCC and another under clang. This draws in GCC's order, so that every figure
// measured with GCC stands and clang sees the same numbers. For the simulator and the tests.
template <int N, class Dist, class Rng>
Eigen::Matrix<double, N, 1> DrawVector(Dist& dist, Rng& rng) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = N - 1; i >= 0; --i) v[i] = dist(rng);
  return v;
}

}  // namespace mocomp

#endif  // MOCOMP_CORE_RANDOM_VECTOR_H_
