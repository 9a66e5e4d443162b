#include "mocomp/io/session_io.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "mocomp_testing.h"

namespace mocomp::io {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mocomp_io_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TrackingSession SmallSession() {
  TrackingSession s = testing::AnalyticSession(1.0);
  s.filter.ots.W_cameras = {{-0.25, 0, 0}, {0.25, 0, 0}};
  s.filter.acceleration_model = AccelerationModel::kStateWithSnapPrior;
  return s;
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

std::string ErrorOf(const std::string& dir) {
  return testing::InvalidArgumentMessage([&] { ReadSession(dir); });
}

TEST(SessionIo, WriteThenReadGivesTheSameSession) {
  const std::string dir = TempDir("roundtrip");
  TrackingSession a = SmallSession();
  a.filter.snap_density = 4.5;  // not the default
  WriteSession(dir, a);
  const TrackingSession b = ReadSession(dir);
  ASSERT_EQ(a.imu.size(), b.imu.size());
  ASSERT_EQ(a.ots.size(), b.ots.size());
  ASSERT_EQ(a.truth_W_T_O.size(), b.truth_W_T_O.size());
  for (size_t i = 0; i < a.imu.size(); ++i) {
    EXPECT_NEAR(a.imu[i].t_s, b.imu[i].t_s, 1e-9);
    EXPECT_LT((a.imu[i].U_a - b.imu[i].U_a).norm(), 1e-9);
  }
  for (size_t i = 0; i < a.ots.size(); ++i) {
    ASSERT_EQ(a.ots[i].num_markers, b.ots[i].num_markers);
    for (int k = 0; k < a.ots[i].num_markers; ++k) {
      EXPECT_LT((a.ots[i].markers[k].W_p - b.ots[i].markers[k].W_p).norm(), 1e-11);
    }
  }
  EXPECT_NEAR(a.filter.ots.noise_along_m, b.filter.ots.noise_along_m, 1e-15);
  EXPECT_LT((a.filter.W_g - b.filter.W_g).norm(), 1e-9);
  EXPECT_TRUE(a.filter.O_T_U.isApprox(b.filter.O_T_U, 1e-11));
  EXPECT_EQ(a.filter.ots.W_cameras.size(), b.filter.ots.W_cameras.size());
  EXPECT_EQ(a.filter.acceleration_model, b.filter.acceleration_model);
  EXPECT_EQ(b.filter.acceleration_model, AccelerationModel::kStateWithSnapPrior);
  EXPECT_NEAR(a.filter.jerk_density, b.filter.jerk_density, 1e-12);
  EXPECT_NEAR(a.filter.snap_density, b.filter.snap_density, 1e-12);
}

TEST(SessionIo, AMotionBankIsWrittenAndReadBack) {
  const std::string dir = TempDir("bank");
  TrackingSession a = SmallSession();
  a.filter.motion_bank = {{AccelerationModel::kImuInput, 0.0},
                          {AccelerationModel::kStateWithJerkPrior, 30.0}};
  a.filter.bank_switch_probability = 0.1;
  a.filter.process_noise = {/*time_constant_s=*/0.3, /*max_scale=*/50.0, /*nis_deadband=*/2.0};
  WriteSession(dir, a);
  const TrackingSession b = ReadSession(dir);
  ASSERT_EQ(b.filter.motion_bank.size(), 2u);
  EXPECT_EQ(b.filter.motion_bank[0].model, AccelerationModel::kImuInput);
  EXPECT_EQ(b.filter.motion_bank[1].model, AccelerationModel::kStateWithJerkPrior);
  EXPECT_DOUBLE_EQ(b.filter.motion_bank[1].density, 30.0);
  EXPECT_DOUBLE_EQ(b.filter.bank_switch_probability, 0.1);
  EXPECT_DOUBLE_EQ(b.filter.process_noise.time_constant_s, 0.3);
  EXPECT_DOUBLE_EQ(b.filter.process_noise.max_scale, 50.0);
  EXPECT_DOUBLE_EQ(b.filter.process_noise.nis_deadband, 2.0);
  // A name that is not a prior is refused with its line.
  std::string config;
  {
    std::ifstream in(dir + "/config.yaml");
    config.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t at = config.find("acceleration-state:30");
  ASSERT_NE(at, std::string::npos) << config;
  WriteFile(dir + "/config.yaml", config.replace(at, 21, "acceleration-state:-3"));
  const std::string why = ErrorOf(dir);
  EXPECT_NE(why.find("motion_bank: imu-input, acceleration-state:J or jerk-state:S"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("not 'acceleration-state:-3'"), std::string::npos) << why;
}

TEST(SessionIo, AConfigThatChoosesNoFilterGetsTheAdaptiveNoiseAndAFixedOneStaysFixed) {
  const std::string dir = TempDir("recording_default");
  // A recording's config written by hand, without a filter section.
  WriteSession(dir, SmallSession());
  WriteFile(dir + "/config.yaml",
            "bodies: {target: {markers: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}}\n");
  const TrackingSession recording = ReadSession(dir);
  EXPECT_TRUE(recording.filter.process_noise.enabled());
  EXPECT_DOUBLE_EQ(recording.filter.process_noise.time_constant_s,
                   RecordingFilterOptions().process_noise.time_constant_s);
  // A session whose filter does not adapt (the simulator's) says so, and reads back the same.
  TrackingSession fixed = SmallSession();
  fixed.filter.process_noise.time_constant_s = 0.0;
  WriteSession(dir, fixed);
  EXPECT_FALSE(ReadSession(dir).filter.process_noise.enabled());
}

TEST(SessionIo, MalformedFilesNameFileLineAndProblem) {
  const std::string dir = TempDir("malformed");
  WriteSession(dir, SmallSession());
  WriteFile(dir + "/imu.csv", "t_ns,wx,wy,wz,ax,ay,az\n1000,0,0,0,0,0,9.8\n2000,0,0,0\n");
  EXPECT_NE(ErrorOf(dir).find("imu.csv:3: 7 columns expected, 4 found"), std::string::npos)
      << ErrorOf(dir);
  WriteFile(dir + "/imu.csv", "t_ns,wx,wy,wz,ax,ay,az\n1000,0,0,zero,0,0,9.8\n");
  EXPECT_NE(ErrorOf(dir).find("imu.csv:2: wz: 'zero' is not a number"), std::string::npos)
      << ErrorOf(dir);
  WriteFile(dir + "/imu.csv", "t,wx,wy,wz,ax,ay,az\n");
  EXPECT_NE(ErrorOf(dir).find("imu.csv:1: header must be t_ns,wx,wy,wz,ax,ay,az"),
            std::string::npos);
  WriteFile(dir + "/imu.csv", "");
  EXPECT_NE(ErrorOf(dir).find("imu.csv: empty file"), std::string::npos) << ErrorOf(dir);
  WriteFile(dir + "/imu.csv", "t_ns,wx,wy,wz,ax,ay,az\n1.5e9,0,0,0,0,0,9.8\n");
  EXPECT_NE(ErrorOf(dir).find("imu.csv:2: t_ns: '1.5e9' is not an integer of nanoseconds"),
            std::string::npos);
  std::filesystem::remove(dir + "/imu.csv");
  EXPECT_NE(ErrorOf(dir).find("imu.csv: cannot open"), std::string::npos);
  WriteFile(dir + "/config.yaml",
            "bodies: {target: {markers: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}}\n"
            "filter:\n  acceleration_model: constant-velocity\n");
  EXPECT_NE(ErrorOf(dir).find("config.yaml:3: acceleration_model: imu-input, "
                              "acceleration-state or jerk-state expected, not "
                              "'constant-velocity'"),
            std::string::npos)
      << ErrorOf(dir);
  WriteFile(dir + "/config.yaml", "bodies: {target: {markers: [[0, 0, 0], [1, 0, 0]]}}\n");
  EXPECT_NE(ErrorOf(dir).find("config.yaml"), std::string::npos);
  EXPECT_NE(ErrorOf(dir).find("3 to 16 markers"), std::string::npos) << ErrorOf(dir);
}

// Found by fuzzing (test/fuzz/crashes): yaml-cpp's own exceptions and a cast of a huge index
// escaped the readers as crashes.
TEST(SessionIo, ANodeOfTheWrongKindOrAHugeIndexIsAnErrorWithFileAndLine) {
  const std::string dir = TempDir("fuzz_found");
  WriteSession(dir, SmallSession());
  WriteFile(dir + "/config.yaml", "bodies:\n  target: 3\n");
  EXPECT_NE(ErrorOf(dir).find("config.yaml:2: "), std::string::npos) << ErrorOf(dir);
  WriteSession(dir, SmallSession());
  WriteFile(dir + "/ots.csv", "t_ns,body,marker,x,y,z,quality\n1000,target,1e300,0,0,1,1\n");
  EXPECT_NE(ErrorOf(dir).find("ots.csv:2: marker: '1e300' is not an index"), std::string::npos)
      << ErrorOf(dir);
}

TEST(SessionIo, NaNAndTimeGoingBackwardsArePassedOnToTheEstimator) {
  const std::string dir = TempDir("nan");
  WriteSession(dir, SmallSession());
  WriteFile(dir + "/imu.csv",
            "t_ns,wx,wy,wz,ax,ay,az\n1000000,0,0,0,0,0,9.8\n3000000,nan,0,0,0,0,9.8\n"
            "2000000,0,0,0,0,0,9.8\n");
  const TrackingSession s = ReadSession(dir);
  ASSERT_EQ(s.imu.size(), 3u);
  EXPECT_TRUE(std::isnan(s.imu[1].U_w.x()));
  EXPECT_LT(s.imu[2].t_s, s.imu[1].t_s);
}

TEST(Tum, MalformedRowsAreNamed) {
  const std::string dir = TempDir("tum");
  WriteFile(dir + "/a.tum", "# t x y z qx qy qz qw\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n");
  const std::string e = testing::InvalidArgumentMessage([&] { ReadTum(dir + "/a.tum"); });
  EXPECT_NE(e.find("a.tum:3: TUM rows are"), std::string::npos) << e;
}

TEST(Tum, ACsvPoseStreamMayNameItsColumns) {
  const std::string dir = TempDir("tum_csv");
  WriteFile(dir + "/a.csv", "t,x,y,z,qx,qy,qz,qw\n0,1,2,3,0,0,0,1\n0.1,1,2,3,0,0,1,0\n");
  const std::vector<StampedPose> p = ReadTum(dir + "/a.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[1].t_s, 0.1);
  EXPECT_DOUBLE_EQ(p[1].T.translation().z(), 3.0);
  // Only before the first row: a line without numbers later is an error.
  WriteFile(dir + "/b.csv", "0,1,2,3,0,0,0,1\nt,x,y,z,qx,qy,qz,qw\n");
  const std::string e = testing::InvalidArgumentMessage([&] { ReadTum(dir + "/b.csv"); });
  EXPECT_NE(e.find("b.csv:2: TUM rows are"), std::string::npos) << e;
}

}  // namespace
}  // namespace mocomp::io
