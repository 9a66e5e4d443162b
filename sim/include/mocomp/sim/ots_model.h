#ifndef MOCOMP_SIM_OTS_MODEL_H_
#define MOCOMP_SIM_OTS_MODEL_H_

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_setup.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp::sim {

// The simulated optical tracking system: the setup the estimators are given (OtsSetup, with
// two camera centres 0.5 m apart by default; latency >= 0 and at least one camera here) and
// how the simulator draws the markers' quality.
struct OtsOptions : OtsSetup {
  OtsOptions() { W_cameras = {{-0.25, 0.0, 0.0}, {0.25, 0.0, 0.0}}; }
  // Each marker's quality is drawn uniformly from [quality_low, 1]; below quality_min it is
  // reported but not used.
  double quality_low = 0.8;

  bool IsValid(std::string* why) const;
  // A task-space config's `ots:` section: the setup's keys and quality_low.
  template <class Archive>
  void Serialize(Archive* a) {
    OtsSetup::Serialize(a);
    a->Visit("quality_low", &quality_low);
  }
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
