#include "mocomp/io/session_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <iomanip>
#include <sstream>
#include <string_view>

#include <fast_float/fast_float.h>
#include <yaml-cpp/yaml.h>

#include "mocomp/core/check.h"
#include "mocomp/io/compensator_config.h"
#include "mocomp/io/csv_reader.h"
#include "mocomp/io/csv_writer.h"
#include "mocomp/io/text_writer.h"
#include "mocomp/io/yaml_reader.h"
#include "tum_rows.h"

namespace mocomp::io {
namespace {

int64_t ToNs(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e9)); }

}  // namespace

namespace {

OtsImuEkfOptions ReadSessionConfigYaml(const std::string& path, double* ots_rate_hz) {
  const YAML::Node root = LoadFile(path);
  const Reader r(path);
  r.OnlyKeys(root, "config.yaml",
             {"robot", "bodies", "ots", "imu", "W_g", "O_T_U", "W_T_B", "H_T_M", "filter", "source",
              "compensator", "supervisor", "O_T_M_des"});
  OtsImuEkfOptions o = RecordingFilterOptions();
  const YAML::Node bodies = root["bodies"];
  if (!bodies || !bodies["target"] || !bodies["target"]["markers"]) {
    r.Fail(root, "bodies.target.markers is needed: the target's marker geometry in O");
  }
  for (const auto& m : bodies["target"]["markers"])
    o.target.markers.push_back(r.Vector3(m, "markers[]"));
  if (const YAML::Node ots = root["ots"]) {
    r.OnlyKeys(ots, "ots",
               {"rate_hz", "latency_s", "quality_min", "noise_lateral", "noise_along", "cameras"});
    double rate = 60.0;
    r.Get(ots, "rate_hz", &rate);
    if (ots_rate_hz) *ots_rate_hz = rate;
    r.Get(ots, "latency_s", &o.ots_latency_s);
    r.Get(ots, "quality_min", &o.quality_min);
    r.Get(ots, "noise_lateral", &o.noise_lateral_m);
    r.Get(ots, "noise_along", &o.noise_along_m);
    if (const YAML::Node c = ots["cameras"]) {
      for (const auto& p : c) o.W_cameras.push_back(r.Vector3(p, "ots.cameras[]"));
    }
  }
  if (const YAML::Node imu = root["imu"]) {
    r.OnlyKeys(imu, "imu",
               {"rate_hz", "gyro_noise_density", "accel_noise_density", "gyro_bias_walk",
                "accel_bias_walk"});
    r.Get(imu, "rate_hz", &o.imu_rate_hz);
    r.Get(imu, "gyro_noise_density", &o.gyro_noise_density);
    r.Get(imu, "accel_noise_density", &o.accel_noise_density);
    r.Get(imu, "gyro_bias_walk", &o.gyro_bias_walk);
    r.Get(imu, "accel_bias_walk", &o.accel_bias_walk);
  }
  if (root["W_g"]) o.W_g = r.Vector3(root["W_g"], "W_g");
  if (root["O_T_U"]) o.O_T_U = r.ReadPose(root["O_T_U"], "O_T_U");
  if (const YAML::Node f = root["filter"]) {
    r.OnlyKeys(f, "filter",
               {"acceleration_model", "jerk_density", "snap_density", "motion_bank",
                "bank_switch_probability", "process_noise_time_constant_s",
                "process_noise_max_scale", "process_noise_nis_deadband", "gate_chi2",
                "reacquire_after_frames", "max_covariance_inflation", "buffer_s", "init_sigma_p_m",
                "init_sigma_theta_rad", "init_sigma_v_mps", "init_sigma_ba_mps2",
                "init_sigma_bw_radps", "init_sigma_a_mps2", "init_sigma_j_mps3"});
    r.GetNamed(f, "acceleration_model", ParseAccelerationModel, AccelerationModelNames(),
               &o.acceleration_model);
    r.Get(f, "jerk_density", &o.jerk_density);
    r.Get(f, "snap_density", &o.snap_density);
    r.GetNamedList(f, "motion_bank", ParseMotionPrior, kMotionPriorNames, &o.motion_bank);
    r.Get(f, "bank_switch_probability", &o.bank_switch_probability);
    r.Get(f, "process_noise_time_constant_s", &o.process_noise.time_constant_s);
    r.Get(f, "process_noise_max_scale", &o.process_noise.max_scale);
    r.Get(f, "process_noise_nis_deadband", &o.process_noise.nis_deadband);
    r.Get(f, "init_sigma_a_mps2", &o.init_sigma_a_mps2);
    r.Get(f, "init_sigma_j_mps3", &o.init_sigma_j_mps3);
    r.Get(f, "gate_chi2", &o.gate_chi2);
    r.Get(f, "reacquire_after_frames", &o.reacquire_after_frames);
    r.Get(f, "max_covariance_inflation", &o.max_covariance_inflation);
    r.Get(f, "buffer_s", &o.buffer_s);
    r.Get(f, "init_sigma_p_m", &o.init_sigma_p_m);
    r.Get(f, "init_sigma_theta_rad", &o.init_sigma_theta_rad);
    r.Get(f, "init_sigma_v_mps", &o.init_sigma_v_mps);
    r.Get(f, "init_sigma_ba_mps2", &o.init_sigma_ba_mps2);
    r.Get(f, "init_sigma_bw_radps", &o.init_sigma_bw_radps);
  }
  std::string why;
  if (!o.IsValid(&why)) r.Fail(root, why);
  return o;
}

}  // namespace

OtsImuEkfOptions RecordingFilterOptions() {
  OtsImuEkfOptions o;
  o.process_noise.time_constant_s = 0.05;
  return o;
}

OtsImuEkfOptions ReadSessionConfig(const std::string& path, double* ots_rate_hz) {
  return WithYamlErrors(path, [&] { return ReadSessionConfigYaml(path, ots_rate_hz); });
}

namespace {

std::vector<ImuSample> ReadImuCsv(const std::string& path) {
  std::vector<ImuSample> imu;
  ReadCsv(path, {"t_ns", "wx", "wy", "wz", "ax", "ay", "az"},
          [&](const std::vector<std::string_view>& f, int line) {
            ImuSample x;
            x.t_s = 1e-9 * static_cast<double>(ParseNs(f[0], path, line));
            const char* names[] = {"wx", "wy", "wz", "ax", "ay", "az"};
            for (int k = 0; k < 3; ++k) x.U_w[k] = ParseCsvNumber(f[1 + k], path, line, names[k]);
            for (int k = 0; k < 3; ++k)
              x.U_a[k] = ParseCsvNumber(f[4 + k], path, line, names[3 + k]);
            imu.push_back(x);
          });
  return imu;
}

std::vector<OtsFrame> ReadOtsCsv(const std::string& path) {
  std::vector<OtsFrame> ots;
  int64_t current_ns = 0;
  bool open = false;
  ReadCsv(path, {"t_ns", "body", "marker", "x", "y", "z", "quality"},
          [&](const std::vector<std::string_view>& f, int line) {
            const int64_t t_ns = ParseNs(f[0], path, line);
            if (f[1] != "target") return;
            if (!open || t_ns != current_ns) {
              ots.emplace_back();
              ots.back().t_rx_s = 1e-9 * static_cast<double>(t_ns);
              current_ns = t_ns;
              open = true;
            }
            MarkerObservation m;
            m.marker = ParseCsvIndex(f[2], path, line, "marker");
            m.W_p << ParseCsvNumber(f[3], path, line, "x"), ParseCsvNumber(f[4], path, line, "y"),
                ParseCsvNumber(f[5], path, line, "z");
            m.quality = ParseCsvNumber(f[6], path, line, "quality");
            MOCOMP_THROW_UNLESS(ots.back().Add(m), path << ":" << line << ": more than "
                                                        << OtsFrame::kMaxMarkers
                                                        << " markers in one frame");
          });
  return ots;
}

}  // namespace

TrackingSession ReadSession(const std::string& dir, bool read_truth) {
  MOCOMP_THROW_UNLESS(IsFolder(dir), dir << ": not a session folder");
  TrackingSession s;
  s.filter = ReadSessionConfig(dir + "/config.yaml", &s.ots_rate_hz);
  // The two files on two threads (an hour is 1.8 M IMU rows and 0.9 M marker rows); a fault in
  // imu.csv is reported first, as when they were read one after the other.
  std::future<std::vector<OtsFrame>> ots =
      std::async(std::launch::async, ReadOtsCsv, dir + "/ots.csv");
  s.imu = ReadImuCsv(dir + "/imu.csv");
  s.ots = ots.get();
  const std::string truth = dir + "/truth/target.tum";
  if (read_truth && IsFile(truth)) s.truth_W_T_O = ReadTum(truth);
  return s;
}

namespace {

void EmitSessionConfig(YAML::Emitter& e, const OtsImuEkfOptions& o, double ots_rate_hz) {
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap << YAML::Key << "target"
    << YAML::Value << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : o.target.markers) EmitVector(e, m);
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "ots" << YAML::Value << YAML::BeginMap << YAML::Key << "rate_hz" << YAML::Value
    << ots_rate_hz << YAML::Key << "latency_s" << YAML::Value << o.ots_latency_s << YAML::Key
    << "quality_min" << YAML::Value << o.quality_min << YAML::Key << "noise_lateral" << YAML::Value
    << o.noise_lateral_m << YAML::Key << "noise_along" << YAML::Value << o.noise_along_m;
  if (!o.W_cameras.empty()) {
    e << YAML::Key << "cameras" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : o.W_cameras) EmitVector(e, c);
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  e << YAML::Key << "imu" << YAML::Value << YAML::BeginMap << YAML::Key << "rate_hz" << YAML::Value
    << o.imu_rate_hz << YAML::Key << "gyro_noise_density" << YAML::Value << o.gyro_noise_density
    << YAML::Key << "accel_noise_density" << YAML::Value << o.accel_noise_density << YAML::Key
    << "gyro_bias_walk" << YAML::Value << o.gyro_bias_walk << YAML::Key << "accel_bias_walk"
    << YAML::Value << o.accel_bias_walk << YAML::EndMap;
  e << YAML::Key << "filter" << YAML::Value << YAML::BeginMap << YAML::Key << "acceleration_model"
    << YAML::Value << AccelerationModelName(o.acceleration_model) << YAML::Key << "jerk_density"
    << YAML::Value << o.jerk_density << YAML::Key << "snap_density" << YAML::Value
    << o.snap_density;
  if (!o.motion_bank.empty()) {
    e << YAML::Key << "motion_bank" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const MotionPrior& prior : o.motion_bank) e << MotionPriorName(prior);
    e << YAML::EndSeq << YAML::Key << "bank_switch_probability" << YAML::Value
      << o.bank_switch_probability;
  }
  // Always written: a config without it reads as RecordingFilterOptions()'s.
  e << YAML::Key << "process_noise_time_constant_s" << YAML::Value
    << o.process_noise.time_constant_s;
  if (o.process_noise.enabled()) {
    e << YAML::Key << "process_noise_max_scale" << YAML::Value << o.process_noise.max_scale
      << YAML::Key << "process_noise_nis_deadband" << YAML::Value << o.process_noise.nis_deadband;
  }
  e << YAML::EndMap;
  e << YAML::Key << "W_g" << YAML::Value;
  EmitVector(e, o.W_g);
  e << YAML::Key << "O_T_U" << YAML::Value;
  EmitPose(e, o.O_T_U);
}

void WriteYaml(const std::string& path, const YAML::Emitter& e) {
  std::ofstream f(path);
  f << e.c_str() << "\n";
  MOCOMP_THROW_UNLESS(f.good(), path << ": writing failed");
}

}  // namespace

void WriteSessionConfig(const std::string& path, const OtsImuEkfOptions& filter, double ots_rate_hz,
                        const CompensatorConfig* compensator) {
  YAML::Emitter e;
  EmitSessionConfig(e, filter, ots_rate_hz);
  if (compensator) {
    EmitCompensatorSections(e, compensator->compensator);
    e << YAML::Key << "O_T_M_des" << YAML::Value;
    EmitPose(e, compensator->O_T_M_des);
  }
  e << YAML::EndMap;
  WriteYaml(path, e);
}

void WriteSession(const std::string& dir, const TrackingSession& s) {
  std::filesystem::create_directories(dir + "/truth");
  WriteSessionConfig(dir + "/config.yaml", s.filter, s.ots_rate_hz);
  {
    TextWriter f(dir + "/imu.csv");
    f.Text("t_ns,wx,wy,wz,ax,ay,az\n");
    for (const ImuSample& x : s.imu) {
      f.Integer(ToNs(x.t_s));
      for (int k = 0; k < 3; ++k) f.Text(",").General(x.U_w[k], 12);
      for (int k = 0; k < 3; ++k) f.Text(",").General(x.U_a[k], 12);
      f.Text("\n");
    }
    f.Close();
  }
  {
    TextWriter f(dir + "/ots.csv");
    f.Text("t_ns,body,marker,x,y,z,quality\n");
    for (const OtsFrame& fr : s.ots) {
      for (int k = 0; k < fr.num_markers; ++k) {
        const MarkerObservation& m = fr.markers[k];
        f.Integer(ToNs(fr.t_rx_s)).Text(",target,").Integer(m.marker);
        for (int a = 0; a < 3; ++a) f.Text(",").General(m.W_p[a], 12);
        f.Text(",").General(m.quality, 12).Text("\n");
      }
    }
    f.Close();
  }
  if (!s.truth_W_T_O.empty()) {
    std::vector<double> t;
    std::vector<Pose> T;
    for (const StampedPose& p : s.truth_W_T_O) {
      t.push_back(p.t_s);
      T.push_back(p.T);
    }
    WriteTum(dir + "/truth/target.tum", t, T);
  }
}

void WriteTum(const std::string& path, const std::vector<double>& t, const std::vector<Pose>& T) {
  MOCOMP_THROW_UNLESS(t.size() == T.size(), "WriteTum: as many times as poses needed");
  TextWriter f(path);
  f.Text(kTumHeader);
  WriteTumRows(f, t, T);
  f.Close();
}

std::vector<StampedPose> ReadTum(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  std::vector<StampedPose> out;
  size_t pos = 0;
  int n = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const char* p = text.data() + pos;
    const char* line_end = text.data() + end;
    pos = end + 1;
    ++n;
    while (p < line_end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p == line_end || *p == '#') continue;
    // A CSV's header line ("t,x,y,z,qx,qy,qz,qw": before the first row, without a digit).
    if (out.empty() && std::none_of(p, line_end, [](char c) { return std::isdigit(c) != 0; })) {
      continue;
    }
    double v[8];
    int k = 0;
    while (k < 8 && p < line_end) {
      const auto [next, ec] = fast_float::from_chars(p, line_end, v[k]);
      if (ec != std::errc()) break;
      ++k;
      p = next;
      // Spaces (TUM) or commas with optional spaces (the same columns as CSV).
      while (p < line_end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',')) ++p;
    }
    MOCOMP_THROW_UNLESS(k == 8 && p == line_end,
                        path << ":" << n << ": TUM rows are 't x y z qx qy qz qw'");
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    MOCOMP_THROW_UNLESS(std::abs(q.norm() - 1.0) < 1e-3,
                        path << ":" << n << ": quaternion is not of unit norm");
    StampedPose sp;
    sp.t_s = v[0];
    sp.T.linear() = q.normalized().toRotationMatrix();
    sp.T.translation() << v[1], v[2], v[3];
    out.push_back(sp);
  }
  return out;
}

}  // namespace mocomp::io
