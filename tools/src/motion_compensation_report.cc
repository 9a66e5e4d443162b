#include "motion_compensation_report.h"

#include <cmath>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "json_fields.h"
#include "mocomp/sim/config/run_csv.h"
#include "report_util.h"

namespace mocomp::tools {

void RunMotionCompensationCommand(const sim::MotionCompensationOptions& base, uint64_t seed,
                                  int num_seeds, const std::string& out_dir, bool plots,
                                  std::ostream& out) {
  SeedStatistics stats;
  nlohmann::json per_seed = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) {
    sim::MotionCompensationOptions o = base;
    o.scenario.seed = seed + static_cast<uint64_t>(k);
    nlohmann::json js;
    js["seed"] = o.scenario.seed;
    int64_t holds = 0;
    for (CompensationMode mode : {CompensationMode::kPaper, CompensationMode::kPredictive}) {
      std::cerr << "\rmotion compensation: seed " << o.scenario.seed << " (" << k + 1 << "/"
                << num_seeds << "), " << CompensationModeName(mode) << "      " << std::flush;
      const sim::MotionCompensationRun run = sim::RunMotionCompensation(o, mode);
      const sim::MotionCompensationSummary& s = run.summary;
      const std::string m = CompensationModeName(mode);
      for (const auto& [key, value] : FlatFigures(s)) {
        stats.Add(m + "." + key, value);
        js[DottedPointer(m + "." + key)] = JsonNumber(value);
      }
      js[m]["hold_reasons"] = s.hold_reasons;
      holds += s.holds;
      if (k == 0) sim::WriteMotionCompensationRunCsv(out_dir + "/" + m + ".csv", run);
    }
    stats.Add("supervisor.holds", static_cast<double>(holds));
    per_seed.push_back(js);
  }
  std::cerr << "\n";

  nlohmann::json summary = stats.ToJson();
  summary["experiment"] = "motion-comp";
  summary["scenario"] = base.scenario.description;
  // The compensator's settings, so that a summary says what produced it.
  const MotionCompensatorOptions& c = base.compensator;
  // Its `compensator:` keys, but the mode: both modes ran.
  summary["compensator"] = ToJson(c);
  summary["compensator"].erase("mode");
  // The EKF's model of the target's motion.
  summary["filter"] = FilterModelJson(base.scenario.target);
  summary["sensors"] = TargetSensorsJson(base.scenario.Target());
  // And the robot side's observer, which shapes the error as much.
  const DisplacementObserverOptions& ob = base.controller.observer;
  summary["observer"] = {{"cutoff_hz", ob.cutoff_hz},
                         {"speed_gain_hz_per_mps", ob.speed_gain_hz_per_mps},
                         {"max_cutoff_hz", ob.max_cutoff_hz},
                         {"lowpass_poles", ob.lowpass_poles}};
  summary["faults"] = nlohmann::json::array();
  for (const sim::SensorFault& f : base.scenario.faults) {
    summary["faults"].push_back({{"kind", sim::SensorFaultKindName(f.kind)},
                                 {"start_s", f.start_s},
                                 {"duration_s", f.duration_s},
                                 {"magnitude", f.magnitude}});
  }
  summary["seeds"] = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) summary["seeds"].push_back(seed + k);
  summary["statistic"] = num_seeds > 1 ? "median over seeds (worst under \"worst\")" : "one seed";
  summary["per_seed"] = per_seed;
  WriteJson(out_dir + "/summary.json", summary);

  const sim::MotionCompensationScenario& sc = base.scenario;
  out << "mocomp motion compensation (paper V.B, Fig. 6): " << sc.description << ", "
      << sc.duration_s << " s, motion range " << stats.Cell("paper.motion_range_mm", 0)
      << " mm and " << stats.Cell("paper.motion_range_deg", 1) << " deg, seeds " << seed << ".."
      << seed + num_seeds - 1 << (num_seeds > 1 ? ", median (worst)" : "") << "\n";
  out << "EKF motion model: " << FilterModelText(sc.target) << "; the predictive mode predicts "
      << (c.respiratory_prediction ? "with a respiratory model and the velocity"
                                   : "with the velocity")
      << "\n";
  out << "target sensors: " << TargetSensorsText(sc.Target()) << "\n";
  out << "virtual-tool error against the true target (and against the OTS, as in the paper)\n\n";
  out << std::left << std::setw(12) << "mode" << std::setw(18) << "RMS mm" << std::setw(18)
      << "max mm" << std::setw(18) << "RMS deg" << std::setw(18) << "max deg" << std::setw(18)
      << "max mm vs OTS"
      << "paper\n";
  for (const char* m : {"paper", "predictive"}) {
    const std::string p = std::string(m) + ".";
    out << std::setw(12) << m << std::setw(18) << stats.Cell(p + "tool_error_mm.rms", 3)
        << std::setw(18) << stats.Cell(p + "tool_error_mm.max", 3) << std::setw(18)
        << stats.Cell(p + "tool_error_deg.rms", 3) << std::setw(18)
        << stats.Cell(p + "tool_error_deg.max", 3) << std::setw(18)
        << stats.Cell(p + "ots_error_mm.max", 3)
        << (std::string(m) == "paper" ? "< 5 mm, within +-1 deg" : "") << "\n";
  }
  out << "\nsupervisor holds " << stats.Cell("supervisor.holds", 0) << " (predictive held for "
      << stats.Cell("predictive.hold_time_s", 2) << " s); largest command speed "
      << stats.Cell("predictive.max_command_speed_mps", 3) << " m/s, acceleration "
      << stats.Cell("predictive.max_command_accel_mps2", 2) << " m/s^2\n";
  for (const sim::SensorFault& f : sc.faults) {
    out << "fault " << sim::SensorFaultKindName(f.kind) << " at " << f.start_s << " s for "
        << f.duration_s << " s: predictive detected after "
        << stats.Cell("predictive.fault_detected_after_s", 3) << " s (n/a: absorbed), final error "
        << stats.Cell("predictive.final_error_mm", 3) << " mm\n";
  }
  out << "predictive RMS mm by stage: EKF estimate "
      << stats.Cell("predictive.estimate_error_mm.rms", 3) << ", command "
      << stats.Cell("predictive.command_error_mm.rms", 3) << ", tool "
      << stats.Cell("predictive.tool_error_mm.rms", 3) << "\n";
  out << "\nwrote " << out_dir << "/summary.json, paper.csv, predictive.csv (seed " << seed
      << ")\n";
  if (plots && RunPlotScript("motion-comp", out_dir)) {
    out << "wrote " << out_dir << "/fig6_paper.png, fig6_predictive.png\n";
  }
}

}  // namespace mocomp::tools
