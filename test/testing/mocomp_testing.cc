#include "mocomp_testing.h"

#include <cstdlib>
#include <filesystem>

#include "mocomp/core/se3.h"

namespace mocomp::testing {

::testing::AssertionResult IsNearPose(const Pose& A, const Pose& B, double tol_m,
                                      double tol_rad) {
  const PoseDistance d = Distance(A, B);
  if (d.translation_m <= tol_m && d.rotation_rad <= tol_rad) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "poses differ by " << d.translation_m << " m (tolerance " << tol_m << ") and "
         << d.rotation_rad << " rad (tolerance " << tol_rad << ")\nA =\n"
         << A.matrix() << "\nB =\n"
         << B.matrix();
}

Pose RandomPose(std::mt19937_64* rng, double scale_m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(*rng), u(*rng), u(*rng), u(*rng)).normalized();
  Pose T = Pose::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() << scale_m * u(*rng), scale_m * u(*rng), scale_m * u(*rng);
  return T;
}

std::vector<DhJoint> MiroLikeDh() {
  constexpr double kDeg = M_PI / 180.0;
  const double d[7] = {0.3105, 0.0, 0.400, 0.0, 0.390, 0.0, 0.078};
  const double alpha[7] = {90, -90, -90, 90, 90, -90, 0};
  const double limit[7] = {170, 120, 170, 120, 170, 120, 170};
  std::vector<DhJoint> joints(7);
  for (int i = 0; i < 7; ++i) {
    joints[i].d_m = d[i];
    joints[i].alpha_rad = alpha[i] * kDeg;
    joints[i].a_m = 0.01 * i;
    joints[i].theta_offset_rad = 0.05 * i;
    joints[i].q_min_rad = -limit[i] * kDeg;
    joints[i].q_max_rad = limit[i] * kDeg;
  }
  return joints;
}

JointVector MidPosture() {
  JointVector q(7);
  q << 0.17, 0.6, 0.0, -1.3, 0.0, 1.0, 0.0;
  return q;
}

std::string SharedDir() {
  const char* dir = std::getenv("MOCOMP_SHARED_DIR");
  if (dir && std::filesystem::is_directory(std::filesystem::path(dir) / "data" / "real")) {
    return dir;
  }
  return "";
}

}  // namespace mocomp::testing
