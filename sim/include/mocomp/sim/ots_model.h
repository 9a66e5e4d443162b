#ifndef MOCOMP_SIM_OTS_MODEL_H_
#define MOCOMP_SIM_OTS_MODEL_H_

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/frames.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp::sim {

// The optical tracking system as config.yaml describes it (DESIGN.md section 5, key `ots`).
struct OtsOptions {
  double rate_hz = 60.0;
  double latency_s = 0.030;
  double quality_min = 0.5;
  double noise_lateral_m = 1.0e-4;  // 1 sigma per marker across the line of sight
  double noise_along_m = 3.0e-4;    // 1 sigma per marker along the line of sight
  // Camera centres in W. The line of sight runs from their mean to the marker.
  std::vector<Eigen::Vector3d> W_cameras{{-0.25, 0.0, 0.0}, {0.25, 0.0, 0.0}};
  // Each marker's quality is drawn uniformly from [quality_low, 1]; below quality_min it is
  // reported but not used.
  double quality_low = 0.8;

  bool IsValid(std::string* why) const;
};

// Marker measurements of the OTS: per-marker Gaussian noise, larger along the line of sight
// than across it, and a quality value per marker. Deterministic for a given seed.
class OtsModel {
 public:
  OtsModel(const OtsOptions& options, uint64_t seed);

  // The markers of `body` at true pose W_T_body, as the OTS sees them.
  void Observe(const MarkerBody& body, const Pose& W_T_body,
               std::vector<MarkerObservation>* observations);

  // Noise of one marker at W_p: a sample with the anisotropic covariance.
  Eigen::Vector3d SampleNoise(const Eigen::Vector3d& W_p);

  // Covariance (m^2) of one marker measurement at W_p.
  Eigen::Matrix3d MarkerCovariance(const Eigen::Vector3d& W_p) const;

  const OtsOptions& options() const { return options_; }

 private:
  Eigen::Vector3d LineOfSight(const Eigen::Vector3d& W_p) const;

  OtsOptions options_;
  Eigen::Vector3d W_center_;
  std::mt19937_64 rng_;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_OTS_MODEL_H_
