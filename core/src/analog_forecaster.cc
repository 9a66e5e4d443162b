#include "mocomp/core/analog_forecaster.h"

#include <array>
#include <limits>

#include "mocomp/core/check.h"

namespace mocomp {
namespace {

constexpr int kMaxNeighbours = 64;
// Added to every squared distance (mm^2): two states alike to the recordings' 0.1 mm resolution
// would otherwise get an unbounded weight.
constexpr double kDistanceFloorMm2 = 1e-4;

}  // namespace

bool AnalogForecasterOptions::IsValid(std::string* why) const {
  if (neighbours < 1 || neighbours > kMaxNeighbours) {
    if (why) *why = "neighbours must be in [1, 64]";
    return false;
  }
  if (library_size < neighbours || library_size > (1 << 20)) {
    if (why) *why = "library_size must be in [neighbours, 2^20]";
    return false;
  }
  return true;
}

AnalogForecaster::AnalogForecaster(const AnalogForecasterOptions& options, int dimension)
    : options_(options) {
  ThrowUnlessValid(options_, "AnalogForecasterOptions");
  MOCOMP_THROW_UNLESS(dimension >= 1, "AnalogForecaster: the dimension must be at least 1");
  states_ = Eigen::MatrixXd::Zero(dimension, options_.library_size);
  displacements_ = Eigen::Matrix3Xd::Zero(3, options_.library_size);
}

void AnalogForecaster::Learn(const Eigen::Ref<const Eigen::VectorXd>& x,
                             const Eigen::Vector3d& displacement_mm) {
  if (x.size() != states_.rows() || !x.allFinite() || !displacement_mm.allFinite()) return;
  states_.col(next_) = x;
  displacements_.col(next_) = displacement_mm;
  next_ = (next_ + 1) % options_.library_size;
  if (size_ < options_.library_size) ++size_;
}

bool AnalogForecaster::Forecast(const Eigen::Ref<const Eigen::VectorXd>& x,
                                Eigen::Vector3d* displacement_mm) const {
  const int k = options_.neighbours;
  if (size_ < k || x.size() != states_.rows() || !x.allFinite()) return false;
  // The k nearest so far, sorted by squared distance (an insertion into a short list: k is a
  // few, the library a thousand).
  std::array<double, kMaxNeighbours> d2;
  std::array<int, kMaxNeighbours> index{};
  d2.fill(std::numeric_limits<double>::infinity());
  for (int i = 0; i < size_; ++i) {
    const double d = (states_.col(i) - x).squaredNorm();
    if (!(d < d2[k - 1])) continue;
    int m = k - 1;
    for (; m > 0 && d2[m - 1] > d; --m) {
      d2[m] = d2[m - 1];
      index[m] = index[m - 1];
    }
    d2[m] = d;
    index[m] = i;
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weights = 0.0;
  for (int m = 0; m < k; ++m) {
    const double w = 1.0 / (d2[m] + kDistanceFloorMm2);
    sum += w * displacements_.col(index[m]);
    weights += w;
  }
  *displacement_mm = sum / weights;
  return true;
}

}  // namespace mocomp
