#ifndef MOCOMP_SIM_STEREO_OTS_H_
#define MOCOMP_SIM_STEREO_OTS_H_

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_stream.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp::sim {

// A stereo optical tracker: two pinhole cameras, 2-D centroid noise, triangulation with OpenCV
// (cv::triangulatePoints), occlusion by ray tests against boxes in a Bullet collision world, a
// quality value per marker and, rarely, a reflection that takes a marker's place. Its stream
// (rate, latency, quality threshold) is the one the estimators are given; their noise figures
// and camera centres follow from the geometry (StereoOts::NoiseAt, CameraCentres).
struct StereoOtsOptions : OtsStream {
  std::vector<Pose> W_T_C{};  // camera poses (z forward, x right); empty: Default() rig
  double focal_px = 1000.0;
  double centroid_noise_px = 0.07;        // 1 sigma per image coordinate
  double quality_low = 0.8;               // quality uniform in [quality_low, 1] ...
  double low_quality_probability = 0.01;  // ... except for these, at 0.3
  double reflection_probability = 0.002;  // per marker and frame
  double reflection_offset_m = 0.015;

  // Two cameras 1.4 m apart about the origin of W, converging along +z on a point 1.9 m away.
  static StereoOtsOptions Default();
  bool IsValid(std::string* why) const;
};

// An axis-aligned box obstacle (in W) that blocks lines of sight while it is active.
struct Occluder {
  Eigen::Vector3d W_center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent_m = Eigen::Vector3d::Constant(0.01);
};

class StereoOts {
 public:
  StereoOts(const StereoOtsOptions& options, uint64_t seed);
  ~StereoOts();
  StereoOts(const StereoOts&) = delete;
  StereoOts& operator=(const StereoOts&) = delete;

  // Replaces the obstacles of the collision world.
  void SetOccluders(const std::vector<Occluder>& occluders);

  // True when both cameras see W_p (no obstacle on either line of sight).
  bool Visible(const Eigen::Vector3d& W_p) const;

  // The markers of a body at its true pose: triangulated positions of the visible ones.
  void Observe(const MarkerBody& body, const Pose& W_T_body,
               std::vector<MarkerObservation>* observations);

  // The camera centres in W (config.yaml `ots.cameras`).
  std::vector<Eigen::Vector3d> CameraCentres() const;

  // The covariance (m^2) of a triangulated marker at W_p, propagated from the centroid noise.
  Eigen::Matrix3d MarkerCovariance(const Eigen::Vector3d& W_p) const;

  // Its 1-sigma noise across (RMS of the two directions) and along the line of sight (m).
  Eigen::Vector2d NoiseAt(const Eigen::Vector3d& W_p) const;

 private:
  struct Bullet;
  // Projects W_p into both cameras, adds pixel_noise (u0, v0, u1, v1) and triangulates.
  Eigen::Vector3d Triangulate(const Eigen::Vector3d& W_p, const Eigen::Vector4d& pixel_noise) const;
  StereoOtsOptions options_;
  std::unique_ptr<Bullet> bullet_;
  std::mt19937_64 rng_;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_STEREO_OTS_H_
