#include "task_space_report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_fields.h"
#include "mocomp/io/csv_writer.h"
#include "mocomp/sim/config/run_csv.h"
#include "report_util.h"

namespace mocomp::tools {
namespace {

struct RunRef {
  const char* speed;     // "slow" / "fast"
  const char* observer;  // "no_observer" / "observer"
  const sim::TaskSpaceRun& run;
};

std::vector<RunRef> Runs(const sim::TaskSpaceExperimentResult& r) {
  return {{"slow", "no_observer", r.slow_no_observer},
          {"slow", "observer", r.slow_observer},
          {"fast", "no_observer", r.fast_no_observer},
          {"fast", "observer", r.fast_observer}};
}

}  // namespace

void RunTaskSpaceCommand(const sim::TaskSpaceExperimentOptions& base, uint64_t seed, int num_seeds,
                         const std::string& out_dir, bool plots, std::ostream& out) {
  SeedStatistics stats;
  nlohmann::json per_seed = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) {
    sim::TaskSpaceExperimentOptions o = base;
    o.seed = seed + static_cast<uint64_t>(k);
    std::cerr << "\rtask-space: seed " << o.seed << " (" << k + 1 << "/" << num_seeds << ")"
              << std::flush;
    const sim::TaskSpaceExperimentResult result = sim::RunTaskSpaceExperiment(o);
    nlohmann::json js;
    js["seed"] = o.seed;
    for (const RunRef& r : Runs(result)) {
      for (const auto& [key, value] : FlatFigures(r.run.summary)) {
        stats.Add(std::string(r.speed) + "." + r.observer + "." + key, value);
        js[r.speed][r.observer][key] = JsonNumber(value);
      }
      if (k == 0) {
        sim::WriteTaskSpaceRunCsv(out_dir + "/" + r.speed + "_" + r.observer + ".csv", r.run);
      }
    }
    per_seed.push_back(js);
  }
  std::cerr << "\n";

  nlohmann::json summary = stats.ToJson();
  summary["experiment"] = "task-space";
  summary["distance_mm"] = 1e3 * base.distance_m;
  summary["slow_speed_mps"] = base.slow_speed_mps;
  summary["fast_speed_mps"] = base.fast_speed_mps;
  summary["settle_threshold_mm"] = 1e3 * base.settle_threshold_m;
  summary["observer_cutoff_hz"] = base.controller.observer.cutoff_hz;
  summary["observer_speed_gain_hz_per_mps"] = base.controller.observer.speed_gain_hz_per_mps;
  summary["observer_lowpass_poles"] = base.controller.observer.lowpass_poles;
  summary["seeds"] = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) summary["seeds"].push_back(seed + k);
  summary["statistic"] = num_seeds > 1 ? "median over seeds (worst under \"worst\")" : "one seed";
  summary["per_seed"] = per_seed;
  WriteJson(out_dir + "/summary.json", summary);

  out << "mocomp task-space experiment (paper V.A, Fig. 4 and 5): " << 1e3 * base.distance_m
      << " mm along W [" << base.W_direction.transpose() << "], seeds " << seed << ".."
      << seed + num_seeds - 1 << (num_seeds > 1 ? ", median (worst)" : "") << "\n\n";
  out << std::left << std::setw(20) << "run" << std::setw(22) << "steady error mm" << std::setw(22)
      << "steady error deg" << std::setw(20) << "settle s (<0.1 mm)"
      << "paper\n";
  const char* paper[4] = {"~1 mm", "< 0.1 mm", "~1 mm", "< 0.1 mm, settles in 0.6 s"};
  int i = 0;
  for (const char* speed : {"slow", "fast"}) {
    for (const char* obs : {"no_observer", "observer"}) {
      const std::string name = std::string(speed) + "." + obs + ".";
      const std::string label =
          std::string(speed) + (std::string(obs) == "observer" ? "  observer" : "  no observer");
      out << std::setw(20) << label << std::setw(22) << stats.Cell(name + "steady_error_mm", 3)
          << std::setw(22) << stats.Cell(name + "steady_error_deg", 4) << std::setw(20)
          << stats.Cell(name + "settle_time_s", 3) << paper[i++] << "\n";
    }
  }
  out << "\nwrote " << out_dir << "/summary.json and the time series of seed " << seed << "\n";
  if (plots && RunPlotScript("task-space", out_dir)) {
    out << "wrote " << out_dir << "/fig4_task_space.png, fig5_slow_errors.png, "
        << "fig5_fast_errors.png\n";
  }
}

}  // namespace mocomp::tools
