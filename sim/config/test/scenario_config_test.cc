#include "mocomp/sim/config/scenario_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "mocomp/io/respiratory_trace.h"
#include "mocomp_testing.h"

namespace mocomp::sim {
namespace {

const std::string kScenarios = std::string(MOCOMP_SOURCE_DIR) + "/config/scenarios/";

// The message of the error that loading the scenario file raises, or "" when it loads.
std::string LoadErrorOf(const std::string& path) {
  return testing::InvalidArgumentMessage([&] { LoadMotionCompensationScenario(path); });
}

bool HaveSharedData() {
  return std::filesystem::is_directory(std::string(MOCOMP_SOURCE_DIR) + "/../shared/data/real");
}

TEST(ScenarioConfig, ShippedScenariosLoad) {
  for (const char* name : {"hand_held", "fast", "long_occlusion", "approach"}) {
    const MotionCompensationOptions o = LoadMotionCompensationScenario(kScenarios + name + ".yaml");
    std::string why;
    EXPECT_TRUE(o.IsValid(&why)) << name << ": " << why;
  }
  const auto fast = LoadMotionCompensationScenario(kScenarios + "fast.yaml");
  EXPECT_DOUBLE_EQ(fast.scenario.target.hand_held.max_frequency_hz, 1.2);
  EXPECT_TRUE(fast.scenario.target.phases.empty());
  const auto longer = LoadMotionCompensationScenario(kScenarios + "long_occlusion.yaml");
  EXPECT_DOUBLE_EQ(longer.scenario.blackout_duration_s, 1.0);
}

TEST(ScenarioConfig, ApproachScenarioHasADesiredRelativeTrajectory) {
  const auto o = LoadMotionCompensationScenario(kScenarios + "approach.yaml");
  const PoseTrajectory& tr = o.scenario.O_T_M_des;
  ASSERT_EQ(tr.times_s().size(), 4u);
  EXPECT_NEAR(tr.At(0.0).translation().z(), 0.15, 1e-12);
  EXPECT_NEAR(tr.At(10.0).translation().z(), 0.10, 1e-12);
  EXPECT_NEAR(tr.At(20.0).translation().z(), 0.05, 1e-12);
}

TEST(ScenarioConfig, DesiredTrajectoryWithUnorderedTimesNamesTheLine) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "mocomp_bad_tool.yaml").string();
  std::ofstream(path)
      << "scenario:\n  O_T_M_des:\n"
         "    - {t_s: 2, pose: {translation: [0, 0, 0.1], rotation_xyzw: [0, 0, 0, 1]}}\n"
         "    - {t_s: 1, pose: {translation: [0, 0, 0.1], rotation_xyzw: [0, 0, 0, 1]}}\n";
  const std::string e = LoadErrorOf(path);
  EXPECT_NE(e.find(path + ":4: O_T_M_des: the waypoint times must increase"), std::string::npos)
      << e;
}

TEST(ScenarioConfig, HandHeldFileStatesTheBuiltInDefault) {
  const MotionCompensationOptions d;
  const auto f = LoadMotionCompensationScenario(kScenarios + "hand_held.yaml");
  EXPECT_EQ(f.scenario.target.hand_held.translation_amplitude_m,
            d.scenario.target.hand_held.translation_amplitude_m);
  EXPECT_EQ(f.scenario.target.hand_held.rotation_amplitude_rad,
            d.scenario.target.hand_held.rotation_amplitude_rad);
  ASSERT_EQ(f.scenario.target.phases.size(), d.scenario.target.phases.size());
  for (size_t i = 0; i < f.scenario.target.phases.size(); ++i) {
    EXPECT_EQ(f.scenario.target.phases[i].visible, d.scenario.target.phases[i].visible);
    EXPECT_EQ(f.scenario.target.phases[i].start_s, d.scenario.target.phases[i].start_s);
  }
  EXPECT_EQ(f.scenario.duration_s, d.scenario.duration_s);
  EXPECT_EQ(f.scenario.target.filter_motion.acceleration_model,
            d.scenario.target.filter_motion.acceleration_model);
  EXPECT_EQ(f.scenario.target.filter_motion.snap_density,
            d.scenario.target.filter_motion.snap_density);
}

TEST(ScenarioConfig, BreathingScenarioReadsTheRealTrace) {
  if (!HaveSharedData()) GTEST_SKIP() << "shared/data/real not found: the real trace is not read";
  const auto o = LoadMotionCompensationScenario(kScenarios + "breathing.yaml");
  const auto& t = o.scenario.target;
  ASSERT_GT(t.trace_t_s.size(), 1000u);
  // 10 Hz samples; the chest marker moves by about 23 mm peak to peak along z.
  EXPECT_NEAR(t.trace_t_s[1] - t.trace_t_s[0], 0.1, 0.02);
  double lo = 1e9, hi = -1e9;
  for (const auto& p : t.trace_W_displacement_m) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  EXPECT_NEAR(hi - lo, 0.023, 0.006);
  // A chest moves smoothly: the scenario sets the EKF's smaller jerk prior.
  EXPECT_EQ(t.filter_motion.acceleration_model, AccelerationModel::kStateWithJerkPrior);
  EXPECT_NEAR(t.filter_motion.jerk_density, 0.1, 1e-12);
  EXPECT_NEAR(o.compensator.predictive_cutoff_hz, 5.0, 1e-12);
}

TEST(ScenarioConfig, BadScenarioNamesFileLineAndProblem) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "mocomp_bad_scenario.yaml").string();
  std::ofstream(path) << "scenario:\n  motion: jogging\n";
  const std::string motion = LoadErrorOf(path);
  EXPECT_NE(motion.find(path + ":2: motion: hand-held or breathing-trace"), std::string::npos)
      << motion;
  std::ofstream(path) << "scenario:\n  motion: breathing-trace\n  trace: {file: nowhere.csv}\n";
  const std::string trace = LoadErrorOf(path);
  EXPECT_NE(trace.find("nowhere.csv: cannot open"), std::string::npos) << trace;
  std::ofstream(path) << "filter:\n  jerk_density: -1\n";
  const std::string jerk = LoadErrorOf(path);
  EXPECT_NE(jerk.find("jerk_density must be positive"), std::string::npos) << jerk;
  std::ofstream(path) << "filter:\n  snap_density: 0\n";
  const std::string snap = LoadErrorOf(path);
  EXPECT_NE(snap.find("snap_density must be positive"), std::string::npos) << snap;
  std::ofstream(path) << "filter:\n  process_noise_max_scale: 0.5\n";
  const std::string scale = LoadErrorOf(path);
  EXPECT_NE(scale.find("filter: process_noise: max_scale must be >= 1"), std::string::npos)
      << scale;
  std::ofstream(path) << "filter: {acceleration_model: kalman}\n";
  const std::string model = LoadErrorOf(path);
  EXPECT_NE(model.find(path + ":1: acceleration_model: imu-input, acceleration-state or "
                              "jerk-state expected, not 'kalman'"),
            std::string::npos)
      << model;
}

TEST(ScenarioConfig, HandHeldJumpAndFaultsReadWithUnitsAndFileLineErrors) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "mocomp_fault_scenario.yaml").string();
  std::ofstream(path) << "scenario:\n"
                         "  hand_held: {rotation_amplitude_deg: [1, 2, 3], sines_per_axis: 2}\n"
                         "  jump: {start_s: 2, duration_s: 0.5, offset_m: [0.01, 0, 0]}\n"
                         "  faults:\n"
                         "    - {kind: ots-late, start_s: 1, duration_s: 2, magnitude: 0.05}\n";
  const MotionCompensationScenario sc = LoadMotionCompensationScenario(path).scenario;
  EXPECT_NEAR(sc.target.hand_held.rotation_amplitude_rad.y(), 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(sc.target.hand_held.sines_per_axis, 2);
  EXPECT_EQ(sc.jump_start_s, 2.0);
  EXPECT_EQ(sc.jump_m, Eigen::Vector3d(0.01, 0.0, 0.0));
  ASSERT_EQ(sc.faults.size(), 1u);
  EXPECT_EQ(sc.faults[0].kind, SensorFaultKind::kOtsLate);
  EXPECT_EQ(sc.faults[0].magnitude, 0.05);

  std::ofstream(path) << "scenario:\n  hand_held: {sines: 2}\n";
  const std::string key = LoadErrorOf(path);
  EXPECT_NE(key.find(path + ":2: unknown key 'sines' in hand_held"), std::string::npos) << key;
  std::ofstream(path) << "scenario:\n  faults:\n    - {kind: cosmic-ray, duration_s: 1}\n";
  const std::string kind = LoadErrorOf(path);
  EXPECT_NE(kind.find(path + ":3: kind: imu-dropout,"), std::string::npos) << kind;
  EXPECT_NE(kind.find("not 'cosmic-ray'"), std::string::npos) << kind;
  std::ofstream(path) << "scenario:\n  faults:\n    - {start_s: 1}\n";
  EXPECT_NE(LoadErrorOf(path).find("faults[]: a kind is needed"), std::string::npos);
  std::ofstream(path) << "scenario:\n  faults:\n    - {kind: imu-nan, duration_s: -1}\n";
  const std::string bad = LoadErrorOf(path);
  EXPECT_NE(bad.find(path + ":3: faults[]: a fault needs a finite start_s, duration_s > 0"),
            std::string::npos)
      << bad;
}

TEST(ScenarioConfig, ReadsOcclusionsAndTheTraceFromTheirFieldLists) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "mocomp_scenario_occlusions.yaml").string();
  std::ofstream(path) << "scenario:\n"
                         "  occlusions:\n"
                         "    - {start_s: 1, end_s: 2, visible: [0, 2]}\n"
                         "    - {start_s: 3, end_s: 3.5}\n";
  const MotionCompensationScenario sc = LoadMotionCompensationScenario(path).scenario;
  ASSERT_EQ(sc.target.phases.size(), 2u);
  EXPECT_EQ(sc.target.phases[0].visible, (std::vector<int>{0, 2}));
  EXPECT_EQ(sc.target.phases[1].start_s, 3.0);
  EXPECT_TRUE(sc.target.phases[1].visible.empty());  // a total blackout

  std::ofstream(path) << "scenario:\n  occlusions:\n    - {start_s: 1, end_s: 2, visible: [16]}\n";
  const std::string marker = LoadErrorOf(path);
  EXPECT_NE(marker.find(path + ":3: occlusions[]: visible: marker indices in [0, 15]"),
            std::string::npos)
      << marker;
  std::ofstream(path) << "scenario:\n  occlusions:\n    - {start_s: 1, stop_s: 2}\n";
  const std::string key = LoadErrorOf(path);
  EXPECT_NE(key.find(path + ":3: unknown key 'stop_s' in occlusions[]"), std::string::npos) << key;
  std::ofstream(path) << "scenario:\n  motion: breathing-trace\n  trace: {start_s: 2}\n";
  EXPECT_NE(LoadErrorOf(path).find(path + ":3: trace.file is needed"), std::string::npos);
  std::ofstream(path) << "scenario:\n  trace: {file: a.csv, offset_s: 2}\n";
  const std::string trace = LoadErrorOf(path);
  EXPECT_NE(trace.find(path + ":2: unknown key 'offset_s' in trace"), std::string::npos) << trace;
}

TEST(RespiratoryTrace, TakesTimeFromTheFrameCounterAndStopsAtTheTerminator) {
  const std::string path = (std::filesystem::temp_directory_path() / "mocomp_trace.csv").string();
  std::ofstream(path) << "\"Frame\";\"Timestamp\";\"x\";\"y\";\"z\"\n0;0;-490,7;4,1;64,7\n"
                         "6;99999;-490,7;4,3;64,2\n12;200;-490,6;4,2;63,9\n18;300;-490,5;4,2;63,7\n"
                         "0;0;0;0;0\n";
  const io::Trace t = io::ReadRespiratoryTrace(path);
  ASSERT_EQ(t.t_s.size(), 4u);
  EXPECT_DOUBLE_EQ(t.t_s[1], 0.1);  // frame 6 at 60 Hz, not the corrupt time stamp
  EXPECT_NEAR(t.p_m[3].z(), 0.0637, 1e-12);
}

}  // namespace
}  // namespace mocomp::sim
