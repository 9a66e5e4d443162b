#include "fuzz_targets.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "mocomp/core/imu_rate_compensator.h"
#include "mocomp/io/arm_model_io.h"
#include "mocomp/io/calibration_session_io.h"
#include "mocomp/io/compensator_config.h"
#include "mocomp/io/diodem.h"
#include "mocomp/io/euroc.h"
#include "mocomp/io/respiratory_trace.h"
#include "mocomp/io/session_io.h"
#include "mocomp/net/igtl_messages.h"
#include "mocomp/net/live_tracker.h"
#include "mocomp/sim/config/scenario_config.h"
#include "mocomp/sim/config/task_space_config.h"

namespace mocomp::fuzz {
namespace {

namespace fs = std::filesystem;

// The readers take paths: each input is written into a scratch folder of this process, removed
// when it exits.
struct ScratchFolder {
  fs::path dir = fs::temp_directory_path() / ("mocomp_fuzz_" + std::to_string(getpid()));
  ScratchFolder() { fs::create_directories(dir); }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const fs::path& Scratch() {
  static const ScratchFolder folder;
  return folder.dir;
}

std::string Write(const std::string& relative, const std::string& bytes) {
  const fs::path p = Scratch() / relative;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  return p.string();
}

// Bad input may only be refused with std::invalid_argument; anything else escapes, and the
// uncaught exception is a crash that the fuzzer reports with its input.
// MOCOMP_FUZZ_VERBOSE=1 prints each refusal (to see what a seed exercises).
template <class F>
void Read(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    if (std::getenv("MOCOMP_FUZZ_VERBOSE")) std::fprintf(stderr, "refused: %s\n", e.what());
  }
}

// Valid companions of the file under test.
constexpr const char* kSessionConfig =
    "bodies:\n  target: {markers: [[0.04, 0, 0], [-0.03, 0.05, 0], [-0.02, -0.05, 0.01], "
    "[0, 0.01, 0.06]]}\n"
    "ots: {rate_hz: 60, latency_s: 0.03, cameras: [[-0.7, 0, 0], [0.7, 0, 0]]}\n"
    "W_g: [0, 0, -9.81]\n";
constexpr const char* kImuCsv =
    "t_ns,wx,wy,wz,ax,ay,az\n"
    "0,0.1,0,0,0,0,9.81\n2000000,0.1,0,0,0,0,9.81\n4000000,0.1,0,0,0,0,9.81\n";
constexpr const char* kOtsCsv =
    "t_ns,body,marker,x,y,z,quality\n"
    "30000000,target,0,0.04,0,1.9,1\n30000000,target,1,-0.03,0.05,1.9,1\n"
    "30000000,target,2,-0.02,-0.05,1.91,1\n";

void Session(const std::string& config, const std::string& imu, const std::string& ots) {
  Write("session/config.yaml", config);
  Write("session/imu.csv", imu);
  Write("session/ots.csv", ots);
  Read([] { io::ReadSession((Scratch() / "session").string()); });
}

constexpr const char* kEurocSensor =
    "T_BS:\n  cols: 4\n  rows: 4\n  data: [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,\n"
    "         0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]\n"
    "rate_hz: 200\ngyroscope_noise_density: 1.7e-4\naccelerometer_noise_density: 2.0e-3\n"
    "gyroscope_random_walk: 1.9e-5\naccelerometer_random_walk: 3.0e-3\n";
constexpr const char* kEurocImu =
    "#timestamp [ns],w_RS_S_x,w_RS_S_y,w_RS_S_z,a_RS_S_x,a_RS_S_y,a_RS_S_z\n"
    "1000000000,0.01,0,0,0,0,9.81\n1005000000,0.01,0,0,0,0,9.81\n";
constexpr const char* kEurocVicon =
    "#timestamp [ns],p_RS_R_x,p_RS_R_y,p_RS_R_z,q_RS_w,q_RS_x,q_RS_y,q_RS_z\n"
    "1000000000,0.1,0.2,1.0,1,0,0,0\n1010000000,0.1,0.2,1.0,1,0,0,0\n";

void Euroc(const std::string& imu, const std::string& vicon) {
  Write("euroc/imu0/sensor.yaml", kEurocSensor);
  Write("euroc/vicon0/sensor.yaml", kEurocSensor);
  Write("euroc/imu0/data.csv", imu);
  Write("euroc/vicon0/data.csv", vicon);
  Read([] { io::ReadEuroc((Scratch() / "euroc").string()); });
}

std::string DiodemHeader(const char* kind) {
  std::string h;
  for (int s = 1; s <= 5; ++s) {
    const std::string seg = "seg" + std::to_string(s);
    if (std::string(kind) == "imu") {
      for (const char* q : {"acc", "gyr"})
        for (const char* a : {"x", "y", "z"}) h += (h.empty() ? "" : ",") + seg + "_" + q + "_" + a;
    } else {
      for (int m = 1; m <= 4; ++m)
        for (const char* a : {"x", "y", "z"})
          h += (h.empty() ? "" : ",") + seg + "_marker" + std::to_string(m) + "_" + a;
    }
  }
  return h + "\n";
}

std::string DiodemRows(const char* kind, int rows) {
  const bool imu = std::string(kind) == "imu";
  std::string out =
      std::string("# sampling frequency: ") + (imu ? "40" : "30") + "\n" + DiodemHeader(kind);
  const int columns = imu ? 30 : 60;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      // Not a straight line in r (the tracker's filled frames are left out), not all zero.
      out += (c ? "," : "") + std::to_string(0.01 * (c % 5) + 1e-4 * ((r * r * 7 + c * 3) % 5) +
                                             (c % 3 == 2 ? 1.0 : 0.0));
    }
    out += "\n";
  }
  return out;
}

void Diodem(const std::string& omc, const std::string& imu) {
  const std::string omc_path = Write("diodem/omc.csv", omc);
  const std::string imu_path = Write("diodem/imu.csv", imu);
  Read([&] { io::ReadDiodem(omc_path, imu_path); });
}

constexpr const char* kCalibrationConfig =
    "robot: default\nbodies:\n  robot: {markers: [[0.03, 0, 0], [0, 0.03, 0], [0, 0, 0.03], "
    "[0.02, 0.02, 0.02]]}\nots: {noise_lateral: 1.0e-4, noise_along: 3.0e-4}\n";
constexpr const char* kCalibrationSamples =
    "sample,q1,q2,q3,q4,q5,q6,q7\n0,0,0.5,0,-1,0,0.5,0\n1,0.1,0.4,0.1,-1.1,0.1,0.6,0.1\n";
constexpr const char* kCalibrationOts =
    "sample,body,marker,x,y,z,quality\n0,robot,0,0.1,0.2,1.5,1\n0,robot,1,0.12,0.2,1.5,1\n"
    "1,robot,0,0.11,0.2,1.5,1\n";

void Calibration(const std::string& config, const std::string& samples, const std::string& ots) {
  Write("calibration/config.yaml", config);
  Write("calibration/samples.csv", samples);
  Write("calibration/ots.csv", ots);
  Read([] { io::ReadCalibrationSession((Scratch() / "calibration").string()); });
}

}  // namespace

void Fuzz_session_config(const std::string& b) { Session(b, kImuCsv, kOtsCsv); }
void Fuzz_session_imu(const std::string& b) { Session(kSessionConfig, b, kOtsCsv); }
void Fuzz_session_ots(const std::string& b) { Session(kSessionConfig, kImuCsv, b); }

// TUM files, and the CSV pose streams of `mocomp calibrate --a-poses/--b-poses`.
void Fuzz_tum(const std::string& b) {
  const std::string path = Write("poses.tum", b);
  Read([&] { io::ReadTum(path); });
}

void Fuzz_euroc_imu(const std::string& b) { Euroc(b, kEurocVicon); }
void Fuzz_euroc_vicon(const std::string& b) { Euroc(kEurocImu, b); }

void Fuzz_diodem_omc(const std::string& b) { Diodem(b, DiodemRows("imu", 8)); }
void Fuzz_diodem_imu(const std::string& b) { Diodem(DiodemRows("omc", 16), b); }

void Fuzz_calibration_config(const std::string& b) {
  Calibration(b, kCalibrationSamples, kCalibrationOts);
}
void Fuzz_calibration_samples(const std::string& b) {
  Calibration(kCalibrationConfig, b, kCalibrationOts);
}
void Fuzz_calibration_ots(const std::string& b) {
  Calibration(kCalibrationConfig, kCalibrationSamples, b);
}

void Fuzz_scenario_yaml(const std::string& b) {
  const std::string path = Write("scenario.yaml", b);
  Read([&] { sim::LoadMotionCompensationScenario(path); });
}

void Fuzz_task_space_yaml(const std::string& b) {
  Read([&] { sim::ParseTaskSpaceConfig(b, "task_space.yaml"); });
}

void Fuzz_arm_model_yaml(const std::string& b) {
  const std::string path = Write("arm.yaml", b);
  Read([&] { io::LoadArmModel(path); });
}

// A stream of OpenIGTLink messages as `mocomp serve` reads it from a socket: headers, bodies of
// any announced size up to the limit, and the decoded samples through the live tracker's EKF.
void Fuzz_igtl_messages(const std::string& b) {
  static const OtsImuEkfOptions filter = [] {
    OtsImuEkfOptions o;
    o.target.markers = {{0.04, 0, 0}, {-0.03, 0.05, 0}, {-0.02, -0.05, 0.01}, {0, 0.01, 0.06}};
    return o;
  }();
  std::optional<net::LiveTracker> tracker(std::in_place, filter);
  // `serve --compensate`'s loop: started by TRANSFORM Robot, stepped per IMU sample, restarted
  // with the filter by STRING Reset.
  std::optional<ImuRateCompensator> compensator;
  const Pose O_T_M_des(Eigen::Translation3d(0.0, 0.0, 0.15));
  const auto* p = reinterpret_cast<const uint8_t*>(b.data());
  size_t at = 0;
  while (b.size() - at >= net::kHeaderBytes) {
    const net::MessageHeader h = net::ParseHeader(p + at);
    if (h.body_bytes > net::kMaxBodyBytes) return;  // the server closes the connection
    const size_t whole = net::kHeaderBytes + static_cast<size_t>(h.body_bytes);
    if (b.size() - at < whole) return;  // waits for the rest
    const net::DecodedMessage m =
        net::DecodeMessage(h, p + at + net::kHeaderBytes, static_cast<size_t>(h.body_bytes));
    if (m.kind == net::MessageKind::kImu) {
      tracker->AddImu(m.imu);
      if (compensator) compensator->Step(m.imu.t_s, tracker->filter(), O_T_M_des);
    }
    if (m.kind == net::MessageKind::kMarkers) tracker->AddOtsFrame(m.frame);
    if (m.kind == net::MessageKind::kTransform && m.header.device == "Robot" && !compensator) {
      compensator.emplace(MotionCompensatorOptions());
      compensator->Reset(m.header.t_s, m.pose);
    }
    if (m.kind == net::MessageKind::kString && m.header.device == "Reset") {
      tracker.emplace(filter);
      compensator.reset();
    }
    at += whole;
  }
}

void Fuzz_compensator_config(const std::string& b) {
  const std::string path = Write("config.yaml", b);
  Read([&] { io::ReadCompensatorConfig(path); });
}

void Fuzz_respiratory_trace(const std::string& b) {
  const std::string path = Write("trace.csv", b);
  Read([&] { io::ReadRespiratoryTrace(path); });
}

}  // namespace mocomp::fuzz
