#include "mocomp/io/euroc.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/io/csv_reader.h"
#include "mocomp/io/session_io.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::io {
namespace {

// Rows of a numeric CSV with a '#' header line and `columns` values each.
std::vector<std::vector<double>> ReadNumericRows(const std::string& path, size_t columns) {
  std::vector<std::vector<double>> rows;
  ForEachCsvLine(path, [&](const std::vector<std::string_view>& fields, int n) {
    if (fields.empty() || fields.front().empty() || fields.front().front() == '#') return;
    MOCOMP_THROW_UNLESS(fields.size() == columns, path << ":" << n << ": " << columns
                                                       << " columns expected, " << fields.size()
                                                       << " found");
    std::vector<double> v;
    for (const std::string_view f : fields) v.push_back(ParseCsvNumber(f, path, n, "value"));
    rows.push_back(std::move(v));
  });
  MOCOMP_THROW_UNLESS(!rows.empty(), path << ": no data rows");
  return rows;
}

Pose ReadSensorExtrinsicYaml(const std::string& path) {
  const YAML::Node root = LoadFile(path);
  const Reader r(path);
  const YAML::Node T = root["T_BS"];
  if (!T || !T["data"]) r.Fail(root, "T_BS: {cols: 4, rows: 4, data: [...]} expected");
  const std::vector<double> d = r.Numbers(T["data"], "T_BS.data", 16);
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = d[i];
  Pose P = Pose::Identity();
  // Re-orthonormalise: the file carries 5 digits.
  P.linear() =
      Eigen::Quaterniond(Eigen::Matrix3d(M.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
  P.translation() = M.topRightCorner<3, 1>();
  return P;
}

Pose ReadSensorExtrinsic(const std::string& path) {
  return WithYamlErrors(path, [&] { return ReadSensorExtrinsicYaml(path); });
}

Pose PoseWxyz(const std::vector<double>& v, size_t at) {  // p(3) then q(w, x, y, z)
  Pose T = Pose::Identity();
  T.translation() << v[at], v[at + 1], v[at + 2];
  T.linear() = Eigen::Quaterniond(v[at + 3], v[at + 4], v[at + 5], v[at + 6])
                   .normalized()
                   .toRotationMatrix();
  return T;
}

// Vicon poses are 10 ms apart; a longer gap is a dropout, not interpolated across.
constexpr double kViconMaxGapS = 0.02;

// The Vicon origin seen from the ground-truth IMU pose, U_p_O = W_R_U^T (W_p_O - W_p_U), at a
// trial time offset: constant for the right offset. Its RMS scatter (m) and its mean.
struct OffsetFit {
  double scatter_m = std::numeric_limits<double>::infinity();
  Eigen::Vector3d U_p_O = Eigen::Vector3d::Zero();
};

OffsetFit FitOffset(const std::vector<StampedPose>& vicon, const std::vector<StampedPose>& W_T_U,
                    size_t step, double offset_s) {
  std::vector<Eigen::Vector3d> c;
  for (size_t k = 0; k < W_T_U.size(); k += step) {
    Pose V;
    if (!TruthAt(vicon, W_T_U[k].t_s - offset_s, &V, kViconMaxGapS)) continue;
    c.push_back(W_T_U[k].T.linear().transpose() * (V.translation() - W_T_U[k].T.translation()));
  }
  OffsetFit fit;
  if (c.size() < 50) return fit;
  for (const auto& x : c) fit.U_p_O += x / static_cast<double>(c.size());
  double sum2 = 0.0;
  for (const auto& x : c) sum2 += (x - fit.U_p_O).squaredNorm();
  fit.scatter_m = std::sqrt(sum2 / c.size());
  return fit;
}

// The Vicon time offset is the one that makes the Vicon origin stand still in the IMU frame of
// the ground truth (a moving MAV gives about 1 mm per ms of error); Vicon poses are interpolated
// between their 10 ms samples, searched in 1 ms steps within +-0.5 s, then in 0.1 ms steps
// around the best. U_R_O is the average of W_R_U^T W_R_O at that offset.
EurocAlignment AlignToGroundTruth(const std::vector<StampedPose>& vicon,
                                  const std::vector<StampedPose>& W_T_U, const std::string& dir) {
  const size_t step = std::max<size_t>(1, W_T_U.size() / 400);
  double best_offset = 0.0;
  OffsetFit best;
  auto consider = [&](double offset_s) {
    const OffsetFit f = FitOffset(vicon, W_T_U, step, offset_s);
    if (f.scatter_m < best.scatter_m) {
      best = f;
      best_offset = offset_s;
    }
  };
  for (int ms = -500; ms <= 500; ++ms) consider(1e-3 * ms);
  const double coarse = best_offset;
  for (int tenth = -10; tenth <= 10; ++tenth) consider(coarse + 1e-4 * tenth);

  EurocAlignment a;
  a.vicon_time_offset_s = best_offset;
  a.position_scatter_m = best.scatter_m;
  std::vector<Eigen::Matrix3d> C;
  for (size_t k = 0; k < W_T_U.size(); k += step) {
    Pose V;
    if (TruthAt(vicon, W_T_U[k].t_s - best_offset, &V, kViconMaxGapS))
      C.push_back(W_T_U[k].T.linear().transpose() * V.linear());
  }
  MOCOMP_THROW_UNLESS(C.size() >= 50, dir << ": the Vicon poses and the ground truth do not "
                                             "overlap within +-0.5 s (50 common samples needed)");
  // Rotations averaged on the manifold about the middle one.
  const Eigen::Matrix3d C0 = C[C.size() / 2];
  Eigen::Vector3d phi = Eigen::Vector3d::Zero();
  for (const auto& c : C) phi += LogSo3(C0.transpose() * c) / static_cast<double>(C.size());
  a.U_T_O.linear() = C0 * ExpSo3(phi);
  a.U_T_O.translation() = best.U_p_O;
  std::vector<double> spread;
  for (const auto& c : C) spread.push_back(LogSo3(a.U_T_O.linear().transpose() * c).norm());
  std::nth_element(spread.begin(), spread.begin() + spread.size() / 2, spread.end());
  a.rotation_spread_rad = spread[spread.size() / 2];
  return a;
}

}  // namespace

TrackingSession ReadEuroc(const std::string& dir, const EurocConversionOptions& o,
                          EurocAlignment* alignment) {
  MOCOMP_THROW_UNLESS(IsFolder(dir + "/imu0") && IsFolder(dir + "/vicon0"),
                      dir << ": not an EuRoC sequence folder (imu0/ and vicon0/ expected)");
  TrackingSession s;
  s.filter = RecordingFilterOptions();
  // vicon0 T_BS: the Vicon body in the body frame B = S (the IMU): U_T_O.
  const Pose U_T_O = ReadSensorExtrinsic(dir + "/vicon0/sensor.yaml");
  OtsImuEkfOptions& f = s.filter;
  const std::string imu_sensor = dir + "/imu0/sensor.yaml";
  WithYamlErrors(imu_sensor, [&] {
    const YAML::Node imu_yaml = LoadFile(imu_sensor);
    const Reader yaml(imu_sensor);
    if (!imu_yaml.IsMap()) yaml.Fail(imu_yaml, "a map of the IMU's noise figures expected");
    yaml.Get(imu_yaml, "gyroscope_noise_density", &f.imu.gyro_noise_density);
    yaml.Get(imu_yaml, "accelerometer_noise_density", &f.imu.accel_noise_density);
    yaml.Get(imu_yaml, "gyroscope_random_walk", &f.imu.gyro_bias_walk);
    yaml.Get(imu_yaml, "accelerometer_random_walk", &f.imu.accel_bias_walk);
    yaml.Get(imu_yaml, "rate_hz", &f.imu.rate_hz);
  });
  f.imu.gyro_noise_density *= o.imu_noise_scale;
  f.imu.accel_noise_density *= o.imu_noise_scale;
  f.imu.gyro_bias_walk *= o.imu_noise_scale;
  f.imu.accel_bias_walk *= o.imu_noise_scale;
  f.O_T_U = Inverse(U_T_O);
  f.W_g = Eigen::Vector3d(0.0, 0.0, -9.81);
  f.ots.latency_s = o.latency_s;
  f.ots.noise_lateral_m = f.ots.noise_along_m = o.marker_noise_m;
  f.ots.quality_min = 0.5;
  const double d = o.virtual_marker_offset_m;
  f.target.markers = {{d, 0.0, 0.0}, {0.0, d, 0.0}, {0.0, 0.0, d}};
  // A pose-driven filter starts with a wide bias prior: EuRoC's accelerometer bias is ~0.1 m/s^2.
  f.init_sigma_ba_mps2 = 0.2;

  for (const auto& v : ReadNumericRows(dir + "/imu0/data.csv", 7)) {
    ImuSample x;
    x.t_s = 1e-9 * v[0];
    x.U_w << v[1], v[2], v[3];
    x.U_a << v[4], v[5], v[6];
    s.imu.push_back(x);
  }
  std::vector<StampedPose> vicon, W_T_U;
  for (const auto& v : ReadNumericRows(dir + "/vicon0/data.csv", 8))
    vicon.push_back({1e-9 * v[0], PoseWxyz(v, 1)});
  const std::string gt = dir + "/state_groundtruth_estimate0/data.csv";
  if (IsFile(gt)) {
    for (const auto& v : ReadNumericRows(gt, 17)) W_T_U.push_back({1e-9 * v[0], PoseWxyz(v, 1)});
  }
  Pose U_T_V = U_T_O;
  double offset = 0.0;
  EurocAlignment a;
  if (o.align_to_ground_truth && !W_T_U.empty()) {
    a = AlignToGroundTruth(vicon, W_T_U, dir);
    offset = a.vicon_time_offset_s;
    U_T_V = a.U_T_O;
    f.O_T_U = Inverse(U_T_V);
  } else {
    a.U_T_O = U_T_O;
  }
  if (alignment) *alignment = a;
  for (const StampedPose& v : vicon) {
    OtsFrame frame;
    frame.t_rx_s = v.t_s + offset + o.latency_s;
    for (int j = 0; j < 3; ++j) frame.Add({j, v.T * f.target.markers[j], 1.0});
    s.ots.push_back(frame);
  }
  if (vicon.size() > 1)
    s.filter.ots.rate_hz = (vicon.size() - 1) / (vicon.back().t_s - vicon.front().t_s);
  for (const StampedPose& x : W_T_U) s.truth_W_T_O.push_back({x.t_s, x.T * U_T_V});
  // The sequence's clock starts at its first IMU sample (double seconds keep ns precision then).
  const double t0 = s.imu.empty() ? 0.0 : s.imu.front().t_s;
  for (auto& x : s.imu) x.t_s -= t0;
  for (auto& x : s.ots) x.t_rx_s -= t0;
  for (auto& x : s.truth_W_T_O) x.t_s -= t0;
  return s;
}

}  // namespace mocomp::io
