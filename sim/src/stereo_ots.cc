#include "mocomp/sim/stereo_ots.h"

#include <btBulletCollisionCommon.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "mocomp/core/check.h"
#include "mocomp/core/random_vector.h"
#include "mocomp/core/se3.h"

namespace mocomp::sim {

StereoOtsOptions StereoOtsOptions::Default() {
  StereoOtsOptions o;
  // Cameras 1.4 m apart converging on a point 1.9 m away: with 0.07 px of centroid noise a
  // marker there is triangulated to 0.1 mm across and 0.3 mm along the line of sight.
  const double toe = std::atan2(0.7, 1.9);
  o.W_T_C = {MakePose({-0.7, 0.0, 0.0}, {0.0, toe, 0.0}),
             MakePose({0.7, 0.0, 0.0}, {0.0, -toe, 0.0})};
  return o;
}

bool StereoOtsOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!OtsStream::IsValid(why)) return false;
  if (W_T_C.size() != 2) return fail("two cameras are needed");
  if (!(focal_px > 0.0 && centroid_noise_px >= 0.0)) return fail("focal_px > 0, noise >= 0");
  if (!(quality_low >= 0.0 && quality_low <= 1.0)) return fail("quality_low must be in [0, 1]");
  if (!(low_quality_probability >= 0.0 && reflection_probability >= 0.0)) {
    return fail("probabilities must be >= 0");
  }
  return true;
}

struct StereoOts::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btBoxShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;

  void Clear() {
    for (auto& o : objects) world.removeCollisionObject(o.get());
    objects.clear();
    shapes.clear();
  }
  ~Bullet() { Clear(); }
};

StereoOts::StereoOts(const StereoOtsOptions& options, uint64_t seed)
    : options_(options), bullet_(std::make_unique<Bullet>()), rng_(seed) {
  if (options_.W_T_C.empty()) {
    const StereoOtsOptions d = StereoOtsOptions::Default();
    options_.W_T_C = d.W_T_C;
  }
  ThrowUnlessValid(options_, "StereoOtsOptions");
}

StereoOts::~StereoOts() = default;

void StereoOts::SetOccluders(const std::vector<Occluder>& occluders) {
  bullet_->Clear();
  for (const Occluder& o : occluders) {
    auto shape = std::make_unique<btBoxShape>(
        btVector3(o.half_extent_m.x(), o.half_extent_m.y(), o.half_extent_m.z()));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    btTransform T;
    T.setIdentity();
    T.setOrigin(btVector3(o.W_center.x(), o.W_center.y(), o.W_center.z()));
    object->setWorldTransform(T);
    bullet_->world.addCollisionObject(object.get());
    bullet_->shapes.push_back(std::move(shape));
    bullet_->objects.push_back(std::move(object));
  }
  bullet_->world.updateAabbs();
}

std::vector<Eigen::Vector3d> StereoOts::CameraCentres() const {
  return {options_.W_T_C[0].translation(), options_.W_T_C[1].translation()};
}

bool StereoOts::Visible(const Eigen::Vector3d& W_p) const {
  if (bullet_->objects.empty()) return true;
  for (const Pose& W_T_C : options_.W_T_C) {
    const Eigen::Vector3d c = W_T_C.translation();
    const btVector3 from(c.x(), c.y(), c.z()), to(W_p.x(), W_p.y(), W_p.z());
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    bullet_->world.rayTest(from, to, hit);
    if (hit.hasHit()) return false;
  }
  return true;
}

Eigen::Vector3d StereoOts::Triangulate(const Eigen::Vector3d& W_p,
                                       const Eigen::Vector4d& pixel_noise) const {
  cv::Mat P[2], x[2];
  for (int i = 0; i < 2; ++i) {
    const Pose C_T_W = Inverse(options_.W_T_C[i]);
    cv::Matx33d K(options_.focal_px, 0, 0, 0, options_.focal_px, 0, 0, 0, 1);
    cv::Matx34d Rt;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) Rt(r, c) = C_T_W.linear()(r, c);
      Rt(r, 3) = C_T_W.translation()[r];
    }
    P[i] = cv::Mat(K * Rt);
    const Eigen::Vector3d C_p = C_T_W * W_p;
    x[i] = (cv::Mat_<double>(2, 1) << options_.focal_px * C_p.x() / C_p.z() + pixel_noise[2 * i],
            options_.focal_px * C_p.y() / C_p.z() + pixel_noise[2 * i + 1]);
  }
  cv::Mat X;
  cv::triangulatePoints(P[0], P[1], x[0], x[1], X);
  return Eigen::Vector3d(X.at<double>(0), X.at<double>(1), X.at<double>(2)) / X.at<double>(3);
}

Eigen::Matrix3d StereoOts::MarkerCovariance(const Eigen::Vector3d& W_p) const {
  // First-order propagation of the centroid noise through the triangulation.
  Eigen::Matrix<double, 3, 4> J;
  const double h = 1e-3;  // px
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector4d d = h * Eigen::Vector4d::Unit(k);
    J.col(k) = (Triangulate(W_p, d) - Triangulate(W_p, -d)) / (2.0 * h);
  }
  const double s2 = options_.centroid_noise_px * options_.centroid_noise_px;
  return s2 * J * J.transpose();
}

Eigen::Vector2d StereoOts::NoiseAt(const Eigen::Vector3d& W_p) const {
  const Eigen::Matrix3d S = MarkerCovariance(W_p);
  const Eigen::Vector3d c =
      0.5 * (options_.W_T_C[0].translation() + options_.W_T_C[1].translation());
  const Eigen::Vector3d u = (W_p - c).normalized();
  const double along2 = u.dot(S * u);
  return {std::sqrt(std::max(0.0, 0.5 * (S.trace() - along2))), std::sqrt(along2)};
}

void StereoOts::Observe(const MarkerBody& body, const Pose& W_T_body,
                        std::vector<MarkerObservation>* observations) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  observations->clear();
  for (size_t j = 0; j < body.markers.size(); ++j) {
    Eigen::Vector3d W_p = W_T_body * body.markers[j];
    if (!Visible(W_p)) continue;
    if (u(rng_) < options_.reflection_probability) {
      // A reflection near the marker is labelled as the marker.
      const Eigen::Vector3d dir = (DrawVector<3>(u, rng_).array() - 0.5).matrix().normalized();
      W_p += options_.reflection_offset_m * dir;
    }
    MarkerObservation o;
    o.marker = static_cast<int>(j);
    std::normal_distribution<double> n(0.0, options_.centroid_noise_px);
    o.W_p = Triangulate(W_p, DrawVector<4>(n, rng_));
    o.quality = u(rng_) < options_.low_quality_probability
                    ? 0.3
                    : options_.quality_low + (1.0 - options_.quality_low) * u(rng_);
    observations->push_back(o);
  }
}

}  // namespace mocomp::sim
