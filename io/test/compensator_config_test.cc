#include "mocomp/io/compensator_config.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp/io/session_io.h"
#include "mocomp_testing.h"

namespace mocomp::io {
namespace {

std::string TempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "mocomp_compensator_config_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(CompensatorConfig, ASessionConfigWithTheCompensatorReadsBackBothParts) {
  const TrackingSession s = testing::AnalyticSession(0.2);
  CompensatorConfig c;
  c.compensator.mode = CompensationMode::kPaper;
  c.compensator.command_cutoff_hz = 7.5;
  c.compensator.velocity_noise_mps = 0.004;
  c.compensator.supervisor.max_speed_mps = 0.3;
  c.compensator.supervisor.W_workspace_center = Eigen::Vector3d(0.1, -0.2, 1.5);
  c.O_T_M_des = MakePose(Eigen::Vector3d(0.0, 0.01, 0.15), Eigen::Vector3d(0.0, 0.0, 0.5));
  const std::string path = TempFile("both.yaml");
  WriteSessionConfig(path, s.filter, &c);

  const OtsImuEkfOptions filter = ReadSessionConfig(path);  // the sections do not disturb it
  EXPECT_EQ(filter.target.markers.size(), s.filter.target.markers.size());
  const CompensatorConfig r = ReadCompensatorConfig(path);
  EXPECT_EQ(r.compensator.mode, CompensationMode::kPaper);
  EXPECT_DOUBLE_EQ(r.compensator.command_cutoff_hz, 7.5);
  EXPECT_DOUBLE_EQ(r.compensator.velocity_noise_mps, 0.004);
  EXPECT_DOUBLE_EQ(r.compensator.supervisor.max_speed_mps, 0.3);
  EXPECT_TRUE(r.has_workspace_center);
  EXPECT_LT((r.compensator.supervisor.W_workspace_center - Eigen::Vector3d(0.1, -0.2, 1.5)).norm(),
            1e-12);
  EXPECT_LT(Distance(r.O_T_M_des, c.O_T_M_des).translation_m, 1e-12);
  EXPECT_LT(Distance(r.O_T_M_des, c.O_T_M_des).rotation_rad, 1e-11);
}

TEST(CompensatorConfig, BadSettingsNameTheFileAndLine) {
  const auto error = [](const std::string& name, const std::string& text) {
    const std::string path = TempFile(name);
    std::ofstream(path) << text;
    return testing::InvalidArgumentMessage([&] { ReadCompensatorConfig(path); });
  };
  const std::string pose = "O_T_M_des: {translation: [0, 0, 0.15], rotation_xyzw: [0, 0, 0, 1]}\n";
  EXPECT_NE(error("none.yaml", "compensator: {mode: paper}\n").find("O_T_M_des is needed"),
            std::string::npos);
  const std::string mode = error("mode.yaml", pose + "compensator:\n  mode: fast\n");
  EXPECT_NE(mode.find("mode.yaml:3: mode: paper or predictive expected"), std::string::npos)
      << mode;
  const std::string key = error("key.yaml", pose + "supervisor:\n  max_speed: 1\n");
  EXPECT_NE(key.find("key.yaml:3: unknown key 'max_speed'"), std::string::npos) << key;
  const std::string value = error("value.yaml", pose + "supervisor: {max_speed_mps: -1}\n");
  EXPECT_NE(value.find("value.yaml"), std::string::npos) << value;
  EXPECT_EQ(error("ok.yaml", pose), "");
}

}  // namespace
}  // namespace mocomp::io
