#include "mocomp/sim/config/task_space_config.h"

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp::sim {
namespace {

std::string ErrorOf(const std::string& yaml) {
  return testing::InvalidArgumentMessage([&] { ParseTaskSpaceConfig(yaml, "test.yaml"); });
}

TEST(YamlConfig, ShippedDefaultFileEqualsTheBuiltInDefaults) {
  const TaskSpaceExperimentOptions defaults;
  const TaskSpaceExperimentOptions shipped =
      LoadTaskSpaceConfig(std::string(MOCOMP_SOURCE_DIR) + "/config/task_space.yaml");
  // Both dumps must agree key by key: the shipped file documents the defaults exactly.
  EXPECT_EQ(DumpTaskSpaceConfig(shipped), DumpTaskSpaceConfig(defaults));
}

TEST(YamlConfig, DumpThenParseRoundTrips) {
  TaskSpaceExperimentOptions o;
  o.controller.observer.cutoff_hz = 0.7;
  o.scenario.ots.latency_s = 0.025;
  o.scenario.nominal_arm.dh[2].d_m = 0.41;
  o.distance_m = 0.05;
  o.W_direction = Eigen::Vector3d(0.0, 1.0, 0.0);
  o.controller.ik.limit_margin_rad = 0.2;
  o.scenario.errors.joint_offset_sigma_rad = 0.004;
  o.scenario.joint_torque_gain = 0.3;
  o.scenario.perfect_model = true;
  const std::string text = DumpTaskSpaceConfig(o);
  const TaskSpaceExperimentOptions back = ParseTaskSpaceConfig(text, "dump");
  EXPECT_EQ(DumpTaskSpaceConfig(back), text);
  // Every section of the file comes back in its struct's units (deg in the file, rad here), to
  // the 10 significant digits the dump writes.
  EXPECT_DOUBLE_EQ(back.controller.observer.cutoff_hz, 0.7);
  EXPECT_NEAR(back.controller.ik.limit_margin_rad, 0.2, 1e-9 * 0.2);
  EXPECT_NEAR(back.scenario.errors.joint_offset_sigma_rad, 0.004, 1e-9 * 0.004);
  EXPECT_DOUBLE_EQ(back.scenario.joint_torque_gain, 0.3);
  EXPECT_TRUE(back.scenario.perfect_model);
  EXPECT_EQ(back.W_direction, o.W_direction);
  EXPECT_DOUBLE_EQ(back.distance_m, 0.05);
}

TEST(YamlConfig, PartialFileKeepsTheOtherDefaults) {
  const auto o =
      ParseTaskSpaceConfig("observer: {cutoff_hz: 1.5}\nots:\n  latency_s: 0.02\n", "partial.yaml");
  EXPECT_DOUBLE_EQ(o.controller.observer.cutoff_hz, 1.5);
  EXPECT_DOUBLE_EQ(o.scenario.ots.latency_s, 0.02);
  EXPECT_DOUBLE_EQ(o.scenario.ots.rate_hz, 60.0);
  EXPECT_EQ(o.scenario.nominal_arm.num_joints(), 7);
}

TEST(YamlConfig, UnknownKeyNamesTheFileLineAndKey) {
  const std::string e = ErrorOf("ots:\n  rate_hz: 60\n  latncy_s: 0.03\n");
  EXPECT_NE(e.find("test.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("latncy_s"), std::string::npos) << e;
}

TEST(YamlConfig, BadValuesAreClearErrors) {
  EXPECT_NE(ErrorOf("ots: {rate_hz: fast}").find("rate_hz: a number expected"), std::string::npos);
  EXPECT_NE(ErrorOf("W_T_B: {translation: [0, 0, 0], rotation_xyzw: [0, 0, 0, 2]}")
                .find("unit quaternion"),
            std::string::npos);
  EXPECT_NE(ErrorOf("q_start_deg: [0, 0, 0]").find("7 numbers expected, 3 found"),
            std::string::npos);
  EXPECT_NE(ErrorOf("ots: {rate_hz: -1}").find("rate_hz must be positive"), std::string::npos);
  EXPECT_NE(ErrorOf("ots: [1, 2").find("test.yaml:"), std::string::npos);
  EXPECT_NE(ErrorOf("bodies: {robot: {markers: [[0, 0, 0]]}}").find("3 or more"),
            std::string::npos);
}

TEST(YamlConfig, TargetBodyIsRefusedRatherThanIgnored) {
  const std::string e =
      ErrorOf("bodies:\n  target: {markers: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}\n");
  EXPECT_NE(e.find("test.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("bodies.target is not read"), std::string::npos) << e;
}

TEST(YamlConfig, MissingFileIsNamed) {
  const std::string e =
      testing::InvalidArgumentMessage([] { LoadTaskSpaceConfig("/nonexistent/config.yaml"); });
  EXPECT_NE(e.find("/nonexistent/config.yaml: no such file"), std::string::npos) << e;
}

}  // namespace
}  // namespace mocomp::sim
