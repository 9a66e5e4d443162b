#include "mocomp/io/euroc.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp::io {
namespace {

// The IMU of a MAV flying loops at up to about 1.5 m/s while it turns.
Pose W_T_U(double t) {
  return MakePose({0.6 * std::sin(1.3 * t), 0.5 * std::cos(0.9 * t), 1.0 + 0.2 * std::sin(2.1 * t)},
                  {0.3 * std::sin(t), 0.2 * std::cos(1.5 * t), 0.5 * t});
}

void WritePoseRow(std::ofstream& f, double t_s, const Pose& T, int extra_columns) {
  const Eigen::Quaterniond q(T.linear());
  f << std::setprecision(17) << static_cast<int64_t>(std::llround(1e9 * t_s));
  for (int i = 0; i < 3; ++i) f << "," << T.translation()[i];
  f << "," << q.w() << "," << q.x() << "," << q.y() << "," << q.z();
  for (int i = 0; i < extra_columns; ++i) f << ",0";
  f << "\n";
}

// A synthetic EuRoC folder: ground truth at 200 Hz, Vicon at 100 Hz whose stamps are
// vicon_late_s behind the IMU's clock, an IMU file (not used by the alignment).
std::string WriteEuroc(const std::string& name, const Pose& U_T_O, double vicon_late_s) {
  const auto dir = std::filesystem::temp_directory_path() / ("mocomp_io_test_euroc_" + name);
  std::filesystem::remove_all(dir);
  for (const char* sub : {"imu0", "vicon0", "state_groundtruth_estimate0"}) {
    std::filesystem::create_directories(dir / sub);
  }
  std::ofstream(dir / "imu0" / "sensor.yaml")
      << "rate_hz: 200\ngyroscope_noise_density: 1.7e-4\ngyroscope_random_walk: 1.9e-5\n"
         "accelerometer_noise_density: 2.0e-3\naccelerometer_random_walk: 3.0e-3\n";
  // The extrinsic in sensor.yaml is wrong on purpose: the alignment replaces it.
  std::ofstream(dir / "vicon0" / "sensor.yaml")
      << "T_BS:\n  cols: 4\n  rows: 4\n  data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n";
  const double t0 = 1000.0;
  std::ofstream imu(dir / "imu0" / "data.csv"),
      gt(dir / "state_groundtruth_estimate0" / "data.csv"), vicon(dir / "vicon0" / "data.csv");
  imu << "#timestamp,w_x,w_y,w_z,a_x,a_y,a_z\n";
  gt << "#timestamp,p,q,v,bw,ba\n";
  vicon << "#timestamp,p,q\n";
  for (int k = 0; k < 200 * 20; ++k) {
    const double t = 0.005 * k;
    imu << std::llround(1e9 * (t0 + t)) << ",0,0,0,0,0,9.81\n";
    WritePoseRow(gt, t0 + t, W_T_U(t), 9);
    // The Vicon samples the marker body at t and stamps it t - vicon_late_s.
    if (k % 2 == 0) WritePoseRow(vicon, t0 + t - vicon_late_s, W_T_U(t) * U_T_O, 0);
  }
  return dir.string();
}

TEST(EurocAlignment, RecoversTheViconTimeOffsetAndExtrinsicBetweenSamples) {
  const Pose U_T_O = MakePose({0.07, -0.03, -0.12}, {0.3, -1.2, 0.1});
  // Neither offset is on the 1 ms search grid nor a multiple of the Vicon's 10 ms period.
  for (double late_s : {0.1837, -0.0412}) {
    EurocAlignment a;
    ReadEuroc(WriteEuroc("offset", U_T_O, late_s), EurocConversionOptions{}, &a);
    EXPECT_NEAR(a.vicon_time_offset_s, late_s, 1e-4) << late_s;
    EXPECT_LT((a.U_T_O.translation() - U_T_O.translation()).norm(), 0.5e-3) << late_s;
    EXPECT_LT(LogSo3(a.U_T_O.linear().transpose() * U_T_O.linear()).norm(), 0.05 * M_PI / 180)
        << late_s;
    EXPECT_LT(a.position_scatter_m, 0.5e-3) << late_s;
  }
}

TEST(EurocAlignment, GroundTruthThatDoesNotOverlapTheViconIsAnError) {
  const std::string dir = WriteEuroc("disjoint", Pose::Identity(), 30.0);
  const std::string e = testing::InvalidArgumentMessage([&] { ReadEuroc(dir); });
  EXPECT_NE(e.find(dir + ": the Vicon poses and the ground truth do not overlap"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace mocomp::io
