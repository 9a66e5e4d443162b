#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "mocomp/calib/time_offset_calibration.h"
#include "mocomp/core/se3.h"
#include "mocomp/io/session_io.h"

namespace mocomp::calib {
namespace {

const std::string kEth = std::string(MOCOMP_SOURCE_DIR) +
                         "/../shared/data/real/handeye_eth_asl/robot_arm_w_color_camera_real";

// The ETH robot arm with a camera (Furrer et al., FSR 2017): base-to-hand poses at 50 Hz and
// the camera's poses in the target frame at 30 Hz, not time-aligned. With A_i = E_T_W (the
// inverse of the camera stream), B_i = H_T_B (the inverse of the arm's): X = W_T_B, Z = E_T_H.
TEST(EthHandEye, TimeOffsetIsFoundByCorrelationAndByTheCalibrationCostAlike) {
  if (!std::filesystem::is_directory(kEth)) GTEST_SKIP() << kEth << " not found: ETH not run";
  std::vector<StampedPose> A =
      io::ReadTum(kEth + "/robot_arm_complete_bag_color_and_ir_target_ir.csv");
  std::vector<StampedPose> B =
      io::ReadTum(kEth + "/robot_arm_complete_bag_color_and_ir_base_link_sr300_hinge.csv");
  ASSERT_EQ(A.size(), 1703u);
  ASSERT_EQ(B.size(), 2817u);
  for (auto& a : A) a.T = Inverse(a.T);
  for (auto& b : B) b.T = Inverse(b.T);
  const TimeOffsetSummary s = SolveAxZbWithTimeOffset(A, B);
  printf(
      "ETH: correlation %.4f s (peak %.3f), refined %.4f +- %.4f s, %d pairs: RMS %.2f mm "
      "%.3f deg (synchronised as stamped: %.2f mm %.3f deg), %zu outliers\n",
      s.correlation_offset_s, s.correlation_peak, s.offset_s, s.sigma_offset_s, s.num_pairs,
      1e3 * s.calibration.rms_translation_m, s.calibration.rms_rotation_rad * 180 / M_PI,
      1e3 * s.without_offset.rms_translation_m, s.without_offset.rms_rotation_rad * 180 / M_PI,
      s.calibration.outliers.size());
  // Measured: -16.5 ms from the speed profiles, -16.6 +- 0.3 ms on the cost; 3.50 mm /
  // 0.623 deg against 4.18 mm / 0.644 deg without the offset.
  EXPECT_NEAR(s.offset_s, s.correlation_offset_s, 3.0 * s.sigma_offset_s + 1e-3);
  EXPECT_GT(s.offset_s, -0.025);
  EXPECT_LT(s.offset_s, -0.010);
  EXPECT_LT(s.sigma_offset_s, 1e-3);
  EXPECT_GT(s.correlation_peak, 0.5);
  EXPECT_LT(s.calibration.rms_translation_m, 0.9 * s.without_offset.rms_translation_m);
  EXPECT_LT(s.calibration.rms_rotation_rad, s.without_offset.rms_rotation_rad);
}

}  // namespace
}  // namespace mocomp::calib
