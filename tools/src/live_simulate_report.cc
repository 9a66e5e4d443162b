#include "live_simulate_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_fields.h"
#include "mocomp/io/compensator_config.h"
#include "mocomp/io/session_io.h"
#include "remote_compensation_link.h"
#include "report_util.h"

namespace mocomp::tools {

void RunLiveMotionCompensationCommand(const sim::MotionCompensationOptions& base,
                                      CompensationMode mode, uint64_t seed, int num_seeds,
                                      const std::string& host, int port, const std::string& out_dir,
                                      std::ostream& out) {
  SeedStatistics stats;
  nlohmann::json per_seed = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) {
    sim::MotionCompensationOptions o = base;
    o.scenario.seed = seed + static_cast<uint64_t>(k);
    std::cerr << "\rsimulate --live: seed " << o.scenario.seed << " (" << k + 1 << "/" << num_seeds
              << ")      " << std::flush;
    RemoteCompensationLink remote(host, port);
    const sim::MotionCompensationRun live = sim::RunMotionCompensation(o, mode, &remote);
    sim::MotionCompensationOptions twin = o;
    twin.command_per_imu_sample = true;
    const sim::MotionCompensationRun here = sim::RunMotionCompensation(twin, mode);
    const sim::MotionCompensationRun cycle = sim::RunMotionCompensation(o, mode);
    nlohmann::json js;
    js["seed"] = o.scenario.seed;
    const auto fl = FlatFigures(live.summary), fh = FlatFigures(here.summary),
               fc = FlatFigures(cycle.summary);
    for (size_t i = 0; i < fl.size(); ++i) {
      const std::string key = fl[i].first;
      stats.Add("live." + key, fl[i].second);
      stats.Add("per_imu_sample." + key, fh[i].second);
      stats.Add("per_robot_cycle." + key, fc[i].second);
      stats.Add("difference." + key, std::abs(fl[i].second - fh[i].second));
      js[DottedPointer("live." + key)] = JsonNumber(fl[i].second);
      js[DottedPointer("per_imu_sample." + key)] = JsonNumber(fh[i].second);
      js[DottedPointer("per_robot_cycle." + key)] = JsonNumber(fc[i].second);
    }
    js["live"]["status_messages"] = remote.status_messages();
    per_seed.push_back(js);
  }
  std::cerr << "\n";
  nlohmann::json summary = stats.ToJson();
  summary["experiment"] = "motion-comp --live";
  summary["mode"] = CompensationModeName(mode);
  summary["server"] = host + ":" + std::to_string(port);
  summary["scenario"] = base.scenario.description;
  summary["statistic"] = num_seeds > 1 ? "median over seeds (worst under \"worst\")" : "one seed";
  summary["per_seed"] = per_seed;
  std::filesystem::create_directories(out_dir);
  WriteJson(out_dir + "/live_summary.json", summary);

  out << "mocomp motion compensation against " << host << ":" << port << " ("
      << CompensationModeName(mode) << "): " << base.scenario.description << ", "
      << base.scenario.duration_s << " s, seeds " << seed << ".." << seed + num_seeds - 1
      << (num_seeds > 1 ? ", median (worst)" : "") << "\n\n";
  constexpr int kW = 20;
  out << std::left << std::setw(32) << "target side" << std::setw(kW) << "RMS mm" << std::setw(kW)
      << "max mm" << std::setw(kW) << "RMS deg" << std::setw(kW) << "max deg" << std::setw(10)
      << "holds"
      << "held s\n";
  const std::pair<const char*, const char*> rows[] = {
      {"live", "mocomp serve --compensate"},
      {"per_imu_sample", "this process, per IMU sample"},
      {"difference", "|live - per IMU sample|"},
      {"per_robot_cycle", "this process, per robot cycle"}};
  for (const auto& [key, label] : rows) {
    const std::string p = std::string(key) + ".";
    const int digits = std::string(key) == "difference" ? 5 : 3;
    out << std::setw(32) << label << std::setw(kW) << stats.Cell(p + "tool_error_mm.rms", digits)
        << std::setw(kW) << stats.Cell(p + "tool_error_mm.max", digits) << std::setw(kW)
        << stats.Cell(p + "tool_error_deg.rms", digits) << std::setw(kW)
        << stats.Cell(p + "tool_error_deg.max", digits) << std::setw(10)
        << stats.Cell(p + "holds", 0) << stats.Cell(p + "hold_time_s", 3) << "\n";
  }
  out << "\nwrote " << out_dir << "/live_summary.json\n";
}

void WriteLiveServerConfig(const sim::MotionCompensationOptions& options, CompensationMode mode,
                           const std::string& path, std::ostream& out) {
  const sim::LiveCompensationSetup setup = sim::LiveCompensationSetupFor(options, mode);
  io::CompensatorConfig c;
  c.compensator = setup.compensator;
  c.O_T_M_des = setup.O_T_M_des;
  c.has_workspace_center = true;
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  io::WriteSessionConfig(path, setup.filter, &c);
  out << "wrote " << path << " (mocomp serve --config " << path << " --compensate)\n";
}

}  // namespace mocomp::tools
