#include "tracking_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "mocomp/calib/tracking_cross_check.h"
#include "mocomp/calib/windowed_smoother.h"
#include "mocomp/io/estimate_writer.h"
#include "mocomp/io/session_io.h"
#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/offline/tracking_replay.h"
#include "report_util.h"

namespace mocomp::tools {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::map<std::string, double> Figures(const TrackingEvaluation& e) {
  // A phase without samples (no 1-marker phase in the scenario, say) has no figures, not zeros.
  auto mm = [](const PoseErrorStats& s, double m) {
    return s.n ? 1e3 * m : std::numeric_limits<double>::quiet_NaN();
  };
  const PoseErrorStats &all = e.outside_blackout, &three = e.three_plus;
  return {{"rms_mm", mm(all, all.rms_m)},
          {"rms_along_mm", mm(all, all.rms_along_m)},
          {"rms_across_mm", mm(all, all.rms_across_m)},
          {"three_plus_rms_along_mm", mm(three, three.rms_along_m)},
          {"three_plus_rms_across_mm", mm(three, three.rms_across_m)},
          {"max_mm", mm(all, all.max_m)},
          {"rms_deg", kDeg * all.rms_rad},
          {"max_deg", kDeg * all.max_rad},
          {"three_plus_max_mm", mm(three, three.max_m)},
          {"three_plus_rms_mm", mm(three, three.rms_m)},
          {"one_two_max_mm", mm(e.one_two, e.one_two.max_m)},
          {"one_two_rms_mm", mm(e.one_two, e.one_two.rms_m)},
          {"two_rms_mm", mm(e.two, e.two.rms_m)},
          {"two_max_mm", mm(e.two, e.two.max_m)},
          {"one_rms_mm", mm(e.one, e.one.rms_m)},
          {"one_max_mm", mm(e.one, e.one.max_m)},
          {"blackout_max_mm", mm(e.blackout, e.blackout.max_m)},
          {"after_blackout_max_mm", mm(e.after_blackout, e.after_blackout.max_m)},
          {"blackout_sigma_ratio", e.blackout_sigma_ratio},
          {"recovery_s", e.recovery_s},
          {"lag_ms", 1e3 * e.lag_s},
          {"nees_in_bounds", e.nees_in_bounds},
          {"nis_in_bounds", e.nis_in_bounds},
          {"nees_mean", e.nees_mean},
          {"nis_mean_per_dof", e.nis_mean_per_dof}};
}

// The smoothers and the cross-checks of one seed, into stats and js.
void RunSmoothers(const TrackingSession& session, const TrackingEstimate& tight, bool write,
                  const std::string& out_dir, SeedStatistics* stats, nlohmann::json* js) {
  calib::WindowedSmootherOptions batch_options, window_options;
  window_options.window_s = 1.0;
  window_options.compute_covariance = false;
  const calib::SmootherResult batch = calib::SmoothSession(session, batch_options, &tight);
  const calib::SmootherResult window = calib::SmoothSession(session, window_options, &tight);
  for (const auto& [name, r] :
       {std::pair<const char*, const calib::SmootherResult*>{"batch", &batch},
        {"window", &window}}) {
    for (const auto& [key, value] : Figures(EvaluateTracking(session, r->estimate))) {
      stats->Add(std::string(name) + "." + key, value);
      (*js)[name][key] = JsonNumber(value);
    }
    stats->Add(std::string(name) + ".ceres_s", r->summary.solve_time_s);
    if (write) {
      const std::string base_name = out_dir + "/smoothed_" + name;
      io::WriteEstimate(base_name + ".tum", base_name + ".csv", r->estimate,
                        /*with_filter_files=*/false);
    }
  }
  struct Check {
    const char* name;
    int marker;
    double gyro_scale;
  };
  for (const Check& c :
       {Check{"correct", -1, 1.0}, Check{"marker_off", 0, 1.0}, Check{"gyro_small", -1, 0.1}}) {
    TrackingSession s = session;
    if (c.marker >= 0) s.filter.target.markers[c.marker].x() += 3e-3;
    s.filter.imu.gyro_noise_density *= c.gyro_scale;
    const TrackingEstimate ekf =
        c.marker < 0 && c.gyro_scale == 1.0 ? tight : ReplayTracking(s, TrackingMode::kTight);
    const calib::CrossCheckResult cc = calib::CrossCheckEkf(ekf, batch, session.filter.O_T_U);
    const std::string k = std::string("cross_check.") + c.name;
    stats->Add(k + ".flagged", cc.flagged ? 1.0 : 0.0);
    stats->Add(k + ".disagreeing_fraction", cc.disagreeing_fraction);
    (*js)["cross_check"][c.name] = {{"flagged", cc.flagged},
                                    {"disagreeing_fraction", cc.disagreeing_fraction},
                                    {"nd2_mean", JsonNumber(cc.nd2_mean)}};
  }
}

}  // namespace

void RunTrackingCommand(const sim::TrackingScenario& base, uint64_t seed, int num_seeds,
                        const std::string& out_dir, bool plots, bool smoother, std::ostream& out) {
  const TrackingMode modes[] = {TrackingMode::kTight, TrackingMode::kLoose, TrackingMode::kOtsOnly};
  SeedStatistics stats;
  nlohmann::json per_seed = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) {
    sim::TrackingScenario sc = base;
    sc.seed = seed + static_cast<uint64_t>(k);
    std::cerr << "\rtracking: seed " << sc.seed << " (" << k + 1 << "/" << num_seeds << ")"
              << std::flush;
    const TrackingSession session = sim::SimulateTrackingSession(sc);
    if (k == 0) io::WriteSession(out_dir + "/session", session);
    nlohmann::json js;
    js["seed"] = sc.seed;
    TrackingEstimate tight;
    for (TrackingMode mode : modes) {
      const TrackingEstimate est = ReplayTracking(session, mode);
      if (mode == TrackingMode::kTight) tight = est;
      const TrackingEvaluation ev = EvaluateTracking(session, est);
      for (const auto& [key, value] : Figures(ev)) {
        stats.Add(std::string(TrackingModeName(mode)) + "." + key, value);
        js[TrackingModeName(mode)][key] = JsonNumber(value);
      }
      if (k == 0) {
        const std::string base_name = out_dir + "/estimate_" + TrackingModeName(mode);
        io::WriteEstimate(base_name + ".tum", base_name + ".csv", est, /*with_filter_files=*/true);
      }
    }
    if (smoother) RunSmoothers(session, tight, k == 0, out_dir, &stats, &js);
    per_seed.push_back(js);
  }
  std::cerr << "\n";

  nlohmann::json summary = stats.ToJson();
  summary["experiment"] = "tracking";
  summary["filter"] = FilterModelJson(base);
  summary["sensors"] = TargetSensorsJson(base);
  summary["seeds"] = nlohmann::json::array();
  for (int k = 0; k < num_seeds; ++k) summary["seeds"].push_back(seed + k);
  summary["per_seed"] = per_seed;
  WriteJson(out_dir + "/summary.json", summary);

  out << "mocomp tracking experiment (paper IV): " << base.duration_s << " s, "
      << (base.breathing ? "breathing" : "hand-held") << " motion, seeds " << seed << ".."
      << seed + num_seeds - 1 << (num_seeds > 1 ? ", median (worst)" : "") << "\n";
  out << "EKF motion model: " << FilterModelText(base) << "\n";
  out << "target sensors: " << TargetSensorsText(base) << "\n";
  out << "errors after a 2 s start-up outside total blackouts; 3+ / 1-2: by markers seen\n\n";
  out << std::left << std::setw(10) << "mode" << std::setw(18) << "RMS mm" << std::setw(18)
      << "max mm" << std::setw(18) << "max 3+ mm" << std::setw(18) << "max 1-2 mm" << std::setw(18)
      << "RMS deg" << std::setw(14) << "lag ms"
      << "\n";
  for (TrackingMode mode : modes) {
    const std::string m = TrackingModeName(mode);
    out << std::setw(10) << m << std::setw(18) << stats.Cell(m + ".rms_mm", 3) << std::setw(18)
        << stats.Cell(m + ".max_mm", 3) << std::setw(18) << stats.Cell(m + ".three_plus_max_mm", 3)
        << std::setw(18) << stats.Cell(m + ".one_two_max_mm", 3) << std::setw(18)
        << stats.Cell(m + ".rms_deg", 4) << std::setw(14) << stats.Cell("" + m + ".lag_ms", 1)
        << "\n";
  }
  if (smoother) {
    for (const char* m : {"batch", "window"}) {
      out << std::setw(10) << m << std::setw(18) << stats.Cell(std::string(m) + ".rms_mm", 3)
          << std::setw(18) << stats.Cell(std::string(m) + ".max_mm", 3) << std::setw(18)
          << stats.Cell(std::string(m) + ".three_plus_max_mm", 3) << std::setw(18)
          << stats.Cell(std::string(m) + ".one_two_max_mm", 3) << std::setw(18)
          << stats.Cell(std::string(m) + ".rms_deg", 4) << std::setw(14)
          << stats.Cell(std::string(m) + ".lag_ms", 1) << "\n";
    }
    out << "(batch: the whole session; window: 1 s fixed lag, each state as it leaves the "
           "window; both at the OTS frame times)\n";
  }
  out << "\ntight: RMS " << stats.Cell("tight.rms_along_mm", 3) << " mm along the line of sight, "
      << stats.Cell("tight.rms_across_mm", 3) << " mm across (per axis); with 3+ markers "
      << stats.Cell("tight.three_plus_rms_along_mm", 3) << " / "
      << stats.Cell("tight.three_plus_rms_across_mm", 3) << " mm\n";
  out << "tight with 2 / 1 markers: RMS " << stats.Cell("tight.two_rms_mm", 3) << " / "
      << stats.Cell("tight.one_rms_mm", 3) << " mm, max " << stats.Cell("tight.two_max_mm", 3)
      << " / " << stats.Cell("tight.one_max_mm", 3) << " mm\n";
  out << "tight: blackout error / own 3 sigma " << stats.Cell("tight.blackout_sigma_ratio", 2)
      << ", back below 0.2 mm after " << stats.Cell("tight.recovery_s", 3) << " s"
      << "; NEES in 95% bounds " << stats.Cell("tight.nees_in_bounds", 3) << " (mean "
      << stats.Cell("tight.nees_mean", 2) << ", expected 6), NIS in bounds "
      << stats.Cell("tight.nis_in_bounds", 3) << " (mean/dof "
      << stats.Cell("tight.nis_mean_per_dof", 2) << ")\n";
  if (smoother) {
    out << "batch smoother: NEES mean " << stats.Cell("batch.nees_mean", 2) << " (expected 6), "
        << stats.Cell("batch.ceres_s", 2)
        << " s in Ceres; window: " << stats.Cell("window.ceres_s", 2)
        << " s\ncross-check of the EKF against the batch smoother, states that disagree "
           "(flagged when above 5 %; 1 if flagged):\n";
    for (const char* c : {"correct", "marker_off", "gyro_small"}) {
      const std::string k = std::string("cross_check.") + c;
      out << "  " << std::setw(12) << c << std::setw(18)
          << stats.Cell(k + ".disagreeing_fraction", 3) << "flagged "
          << stats.Cell(k + ".flagged", 0) << "\n";
    }
  }
  out << "\nwrote " << out_dir << "/summary.json, " << out_dir << "/session (seed " << seed
      << ") and estimate_{tight,loose,ots-only}.{tum,csv}\n";
  if (plots && RunPlotScript("tracking", out_dir)) out << "wrote " << out_dir << "/tracking.png\n";
}

}  // namespace mocomp::tools
