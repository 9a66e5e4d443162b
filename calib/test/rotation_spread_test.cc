#include "mocomp/calib/rotation_spread.h"

#include <random>

#include <gtest/gtest.h>

#include "mocomp/core/random_vector.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<Pose> About(const Eigen::Vector3d& axis, double max_deg, int n) {
  std::vector<Pose> poses;
  for (int k = 0; k < n; ++k) {
    poses.push_back(MakePose(Eigen::Vector3d(0.1 * k, 0.02 * k, 0.5),
                             axis.normalized() * (max_deg * kDeg * k / (n - 1))));
  }
  return poses;
}

TEST(RotationSpread, RotationsAboutOneAxisNameTheMissingOnes) {
  // The tool turned about its z axis only (the classic degenerate hand-eye data set): the
  // weakest direction is then any in the x-y plane, and the warning names it.
  const Pose tilt = MakePose(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, 0.0, 0.0));
  std::vector<Pose> poses;
  for (const Pose& T : About(Eigen::Vector3d::UnitZ(), 90.0, 12)) poses.push_back(tilt * T);
  const RotationSpread s = MeasureRotationSpread(poses, "the B poses");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("the B poses: hardly any rotation about"), std::string::npos)
      << s.warnings[0];
  EXPECT_LT(std::abs(s.weakest_axis.z()), 1e-6);  // in the plane the poses never turn in
  EXPECT_NEAR(s.max_angle_rad, 90.0 * kDeg, 1e-9);
}

TEST(RotationSpread, ASingleWeakBodyAxisIsNamedByItsLetter) {
  // Turns about x and y, none about the poses' own z.
  std::vector<Pose> poses;
  for (int k = 0; k < 10; ++k) {
    poses.push_back(MakePose(Eigen::Vector3d::Zero(),
                             Eigen::Vector3d(0.6 * std::sin(k), 0.6 * std::cos(1.3 * k), 0.0)));
  }
  const RotationSpread s = MeasureRotationSpread(poses, "the A poses");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("hardly any rotation about their own z axis"), std::string::npos)
      << s.warnings[0];
}

TEST(RotationSpread, SmallRotationsWarnWithTheLargestAngle) {
  std::vector<Pose> poses = About(Eigen::Vector3d(1.0, 1.0, 0.0), 8.0, 6);
  poses.push_back(MakePose(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 5.0 * kDeg)));
  const RotationSpread s = MeasureRotationSpread(poses, "the A poses");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("the largest rotation between two poses is"), std::string::npos)
      << s.warnings[0];
}

TEST(RotationSpread, RotationsAboutEveryAxisGiveNoWarning) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-45.0 * kDeg, 45.0 * kDeg);
  std::vector<Pose> poses;
  for (int k = 0; k < 20; ++k) {
    poses.push_back(MakePose(Eigen::Vector3d::Zero(), DrawVector<3>(u, rng)));
  }
  const RotationSpread s = MeasureRotationSpread(poses, "the B poses");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  EXPECT_GT(s.axis_excitation[0], 0.2 * s.axis_excitation[2]);
}

TEST(RotationSpread, FewerThanTwoPosesSayThereIsNothingToCalibrateFrom) {
  EXPECT_EQ(MeasureRotationSpread({}, "x").warnings.size(), 1u);
  EXPECT_EQ(MeasureRotationSpread({Pose::Identity()}, "x").warnings.size(), 1u);
}

}  // namespace
}  // namespace mocomp::calib
