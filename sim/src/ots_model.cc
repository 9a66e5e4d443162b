#include "mocomp/sim/ots_model.h"

#include "mocomp/core/check.h"
#include "mocomp/core/random_vector.h"

namespace mocomp::sim {

bool OtsOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!OtsSetup::IsValid(why)) return false;
  if (!(latency_s >= 0.0)) return fail("latency_s must be >= 0");
  if (!(quality_low >= 0.0 && quality_low <= 1.0)) return fail("quality_low must be in [0, 1]");
  if (W_cameras.empty()) return fail("at least one camera centre is needed");
  return true;
}

OtsModel::OtsModel(const OtsOptions& options, uint64_t seed) : options_(options), rng_(seed) {
  ThrowUnlessValid(options_, "OtsOptions");
  W_center_.setZero();
  for (const auto& c : options_.W_cameras) W_center_ += c;
  W_center_ /= static_cast<double>(options_.W_cameras.size());
}

Eigen::Vector3d OtsModel::LineOfSight(const Eigen::Vector3d& W_p) const {
  const Eigen::Vector3d d = W_p - W_center_;
  const double n = d.norm();
  return n > 1e-9 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitZ();
}

Eigen::Matrix3d OtsModel::MarkerCovariance(const Eigen::Vector3d& W_p) const {
  const Eigen::Vector3d u = LineOfSight(W_p);
  const double sl2 = options_.noise_lateral_m * options_.noise_lateral_m;
  const double sa2 = options_.noise_along_m * options_.noise_along_m;
  return sl2 * Eigen::Matrix3d::Identity() + (sa2 - sl2) * u * u.transpose();
}

Eigen::Vector3d OtsModel::SampleNoise(const Eigen::Vector3d& W_p) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector3d u = LineOfSight(W_p);
  const Eigen::Vector3d e1 = u.unitOrthogonal();
  const Eigen::Vector3d e2 = u.cross(e1);
  // [along, lateral 1, lateral 2], drawn in the order GCC drew the three operands before.
  const Eigen::Vector3d z = DrawVector<3>(n01, rng_);
  return options_.noise_along_m * z[0] * u + options_.noise_lateral_m * (z[1] * e1 + z[2] * e2);
}

void OtsModel::Observe(const MarkerBody& body, const Pose& W_T_body,
                       std::vector<MarkerObservation>* observations) {
  std::uniform_real_distribution<double> quality(options_.quality_low, 1.0);
  observations->clear();
  for (size_t j = 0; j < body.markers.size(); ++j) {
    MarkerObservation o;
    o.marker = static_cast<int>(j);
    const Eigen::Vector3d W_p = W_T_body * body.markers[j];
    o.W_p = W_p + SampleNoise(W_p);
    o.quality = quality(rng_);
    observations->push_back(o);
  }
}

}  // namespace mocomp::sim
