#include "mocomp_testing.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "mocomp/core/random_vector.h"
#include "mocomp/core/se3.h"

namespace mocomp::testing {

Pose AnalyticMotion::W_T_O(double t) const {
  Pose T = Pose::Identity();
  T.linear() = ExpSo3({0.2, 0.1, -0.3}) * ExpSo3(w_body * t);
  for (int i = 0; i < 3; ++i) T.translation()[i] = amp[i] * std::sin(2 * M_PI * freq[i] * t);
  T.translation() += origin;
  return T;
}

Eigen::Vector3d AnalyticMotion::Velocity(double t) const {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const double w = 2 * M_PI * freq[i];
    v[i] = amp[i] * w * std::cos(w * t);
  }
  return v;
}

ImuSample AnalyticMotion::Imu(double t) const {
  Eigen::Vector3d acc;
  for (int i = 0; i < 3; ++i) {
    const double w = 2 * M_PI * freq[i];
    acc[i] = -amp[i] * w * w * std::sin(w * t);
  }
  ImuSample s;
  s.t_s = t;
  s.U_w = w_body;
  s.U_a = W_T_O(t).linear().transpose() * (acc - W_g);
  return s;
}

MarkerBody AnalyticTarget() {
  return MarkerBody{{{0.04, 0, 0}, {-0.03, 0.05, 0}, {-0.02, -0.05, 0.01}, {0.0, 0.01, 0.06}}};
}

TrackingSession AnalyticSession(double duration_s, double hide_from_s, double hide_to_s) {
  constexpr double kImuRateHz = 500.0, kOtsRateHz = 60.0, kLatencyS = 0.030;
  const AnalyticMotion m;
  const MarkerBody body = AnalyticTarget();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto noise = [&](double sigma) {
    return Eigen::Vector3d(sigma * DrawVector<3>(n, rng));
  };
  TrackingSession s;
  s.filter.target = body;
  s.filter.W_g = m.W_g;
  s.filter.ots.latency_s = kLatencyS;
  s.filter.ots.rate_hz = kOtsRateHz;
  const int n_imu = static_cast<int>(std::lround(duration_s * kImuRateHz));
  for (int k = 0; k <= n_imu; ++k) {
    const double t = k / kImuRateHz;
    ImuSample imu = m.Imu(t);
    imu.U_a += noise(0.02);
    s.imu.push_back(imu);
    s.truth_W_T_O.push_back({t, m.W_T_O(t)});
  }
  const int n_ots = static_cast<int>(std::floor(duration_s * kOtsRateHz));
  for (int k = 0; k <= n_ots; ++k) {
    const double t = k / kOtsRateHz;
    const bool hidden = t >= hide_from_s && t < hide_to_s;
    OtsFrame f;
    f.t_rx_s = t + kLatencyS;
    for (int j = 0; j < static_cast<int>(body.markers.size()); ++j) {
      if (hidden && j >= 2) continue;
      f.Add({j, m.W_T_O(t) * body.markers[j] + noise(1e-4), 1.0});
    }
    s.ots.push_back(f);
  }
  return s;
}

::testing::AssertionResult IsNearPose(const Pose& A, const Pose& B, double tol_m, double tol_rad) {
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

Vector6d PoseError(const Pose& estimate, const Pose& truth) {
  Vector6d e;
  e.head<3>() = estimate.translation() - truth.translation();
  e.tail<3>() = LogSo3(truth.linear().transpose() * estimate.linear());
  return e;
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
