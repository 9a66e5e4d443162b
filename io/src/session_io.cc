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
#include "mocomp/io/yaml_fields.h"
#include "mocomp/io/yaml_reader.h"
#include "tum_rows.h"

namespace mocomp::io {
namespace {

int64_t ToNs(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e9)); }

}  // namespace

namespace {

OtsImuEkfOptions ReadSessionConfigYaml(const std::string& path) {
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
    YamlFieldReader::ReadFields(r, ots, "ots", &o.ots);
  }
  if (const YAML::Node imu = root["imu"]) {
    YamlFieldReader::ReadFields(r, imu, "imu", &o.imu);
  }
  if (root["W_g"]) o.W_g = r.Vector3(root["W_g"], "W_g");
  if (root["O_T_U"]) o.O_T_U = r.ReadPose(root["O_T_U"], "O_T_U");
  if (const YAML::Node f = root["filter"]) {
    YamlFieldReader::Read(r, f, "filter", [&o](auto* a) { o.SerializeFilter(a); });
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

OtsImuEkfOptions ReadSessionConfig(const std::string& path) {
  return WithYamlErrors(path, [&] { return ReadSessionConfigYaml(path); });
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
  s.filter = ReadSessionConfig(dir + "/config.yaml");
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

void EmitSessionConfig(YAML::Emitter& e, const OtsImuEkfOptions& o) {
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap << YAML::Key << "target"
    << YAML::Value << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : o.target.markers) EmitVector(e, m);
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  // A copy: Serialize is not const. Every key is written, so that a config without
  // process_noise_time_constant_s (read as RecordingFilterOptions()'s) is never one of ours.
  OtsImuEkfOptions c = o;
  YamlFieldWriter::WriteFields(&e, "ots", c.ots);
  YamlFieldWriter::WriteFields(&e, "imu", c.imu);
  YamlFieldWriter::Write(&e, "filter", [&c](YamlFieldWriter* w) { c.SerializeFilter(w); });
  e << YAML::Key << "W_g" << YAML::Value;
  EmitVector(e, o.W_g);
  e << YAML::Key << "O_T_U" << YAML::Value;
  EmitPose(e, o.O_T_U);
}

}  // namespace

void WriteSessionConfig(const std::string& path, const OtsImuEkfOptions& filter,
                        const CompensatorConfig* compensator) {
  YAML::Emitter e;
  EmitSessionConfig(e, filter);
  if (compensator) {
    EmitCompensatorSections(e, compensator->compensator);
    e << YAML::Key << "O_T_M_des" << YAML::Value;
    EmitPose(e, compensator->O_T_M_des);
  }
  e << YAML::EndMap;
  WriteYamlFile(path, e);
}

void WriteSession(const std::string& dir, const TrackingSession& s) {
  std::filesystem::create_directories(dir + "/truth");
  WriteSessionConfig(dir + "/config.yaml", s.filter);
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
