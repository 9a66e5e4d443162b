#include "tracking_commands.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "json_fields.h"
#include "mocomp/calib/tracking_cross_check.h"
#include "mocomp/calib/windowed_smoother.h"
#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/io/csv_writer.h"
#include "mocomp/io/diodem.h"
#include "mocomp/io/estimate_writer.h"
#include "mocomp/io/euroc.h"
#include "mocomp/io/session_io.h"
#include "mocomp/offline/occlusion_test.h"
#include "mocomp/offline/tracking_evaluation.h"
#include "mocomp/offline/tracking_replay.h"
#include "report_util.h"

namespace mocomp::tools {
namespace {

std::string Stem(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / p.stem()).string();
}

void PrintStats(std::ostream& out, const char* name, const PoseErrorStats& s) {
  constexpr double kDeg = 180.0 / M_PI;
  out << "  " << std::left << std::setw(22) << name;
  if (s.n == 0) {
    out << "no samples\n";
    return;
  }
  out << std::fixed << std::setprecision(3) << "RMS " << 1e3 * s.rms_m << " mm";
  if (std::isfinite(s.rms_along_m)) {
    out << " (" << 1e3 * s.rms_along_m << " along the line of sight, " << 1e3 * s.rms_across_m
        << " across)";
  }
  out << ", max " << 1e3 * s.max_m << " mm; RMS " << std::setprecision(4) << kDeg * s.rms_rad
      << " deg, max " << kDeg * s.max_rad << " deg (" << s.n << " samples)\n";
}

}  // namespace

void AddEstimateCommand(CLI::App& app) {
  struct Args {
    std::string session, out, mode = "tight";
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("estimate", "Run the target-tracking filter on a session folder");
  cmd->add_option("--session", a->session, "Session folder (config.yaml, imu.csv, ots.csv)")
      ->required();
  cmd->add_option("--out", a->out, "Trajectory W_T_O (TUM); FILE.csv gets the states")->required();
  cmd->add_option("--mode", a->mode, "tight (the paper's EKF), loose, ots-only")
      ->check(CLI::IsMember({"tight", "loose", "ots-only"}))
      ->capture_default_str();
  cmd->callback([a]() {
    const TrackingSession session = io::ReadSession(a->session, /*read_truth=*/false);
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    const TrackingMode mode = ParseTrackingMode(a->mode);
    const io::EstimateFilesSummary est =
        io::WriteEstimateFiles(mode, a->out, Stem(a->out) + ".csv", ReplayInPieces(session, mode));
    MOCOMP_THROW_UNLESS(est.rows > 0, a->session << ": the filter never started (no frame "
                                                    "with 3 or more usable target markers)");
    const OtsImuEkfCounters& c = est.counters;
    std::cout << "mocomp estimate (" << a->mode << "): " << est.rows << " poses from " << std::fixed
              << std::setprecision(3) << est.t_first_s << " to " << est.t_last_s
              << " s\n  IMU samples " << c.imu_samples << " (rejected " << c.imu_rejected
              << "), frames fused " << c.frames_fused << ", too old " << c.frames_too_old
              << ", out of order " << c.frames_out_of_order << ", without markers "
              << c.frames_without_markers << "\n  markers used " << c.markers_used << ", dropped "
              << c.markers_dropped << ", gated as outliers " << c.markers_gated
              << "; frames fused after inflating the covariance " << c.frames_inflated
              << ", restarts after a lost estimate " << c.reacquisitions << "\nwrote " << a->out
              << ", " << Stem(a->out) << ".csv, " << Stem(a->out) << "_nis.csv, " << Stem(a->out)
              << "_counters.csv\n";
  });
}

void AddSmoothCommand(CLI::App& app) {
  struct Args {
    std::string session, out;
    double window_s = 0.0, solve_every_s = 0.0;
    bool batch = false, covariance = true;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "smooth", "Smooth a session (Ceres: IMU preintegration, markers, marginalisation)");
  cmd->add_option("--session", a->session, "Session folder (config.yaml, imu.csv, ots.csv)")
      ->required();
  cmd->add_option("--out", a->out,
                  "Trajectory W_T_O (TUM) at the frame times; FILE.csv gets "
                  "the states")
      ->required();
  auto* window = cmd->add_option("--window", a->window_s, "Fixed-lag window length (s)")
                     ->check(CLI::PositiveNumber);
  auto* batch = cmd->add_flag("--batch", a->batch, "One batch over the whole session (default)");
  window->excludes(batch);
  cmd->add_option("--solve-every", a->solve_every_s,
                  "Window mode: solve when a frame is this long after the last solve (s)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->needs(window);
  cmd->add_flag("!--no-covariance", a->covariance, "Do not compute the states' covariances");
  cmd->callback([a]() {
    const TrackingSession session = io::ReadSession(a->session, /*read_truth=*/false);
    calib::WindowedSmootherOptions o;
    if (a->window_s > 0.0) o.window_s = a->window_s;
    o.solve_every_s = a->solve_every_s;
    o.compute_covariance = a->covariance;
    const calib::SmootherResult r = calib::SmoothSession(session, o);
    MOCOMP_THROW_UNLESS(!r.estimate.t_s.empty(), a->session << ": no state could be smoothed");
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    io::WriteEstimate(a->out, Stem(a->out) + ".csv", r.estimate, /*with_filter_files=*/false);
    std::cout << "mocomp smooth ("
              << (o.batch() ? std::string("batch") : "window " + std::to_string(o.window_s) + " s")
              << "): " << r.summary.BriefReport() << "\nwrote " << a->out << ", " << Stem(a->out)
              << ".csv\n";
  });
}

void AddConvertCommand(CLI::App& app) {
  struct Args {
    std::string in, out, omc, imu;
    double marker_noise_m = 1e-3;
    int segment = 1;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert recordings of other formats to a session");
  cmd->require_subcommand(1);
  CLI::App* euroc = cmd->add_subcommand("euroc", "An EuRoC sequence (imu0, vicon0, ground truth)");
  euroc->add_option("--in", a->in, "EuRoC sequence folder")->required();
  euroc->add_option("--out", a->out, "Session folder to write")->required();
  euroc->add_option("--marker-noise", a->marker_noise_m, "Noise of the virtual markers (m)")
      ->capture_default_str();
  euroc->callback([a]() {
    io::EurocConversionOptions o;
    o.marker_noise_m = a->marker_noise_m;
    io::EurocAlignment al;
    const TrackingSession s = io::ReadEuroc(a->in, o, &al);
    io::WriteSession(a->out, s);
    std::cout << "mocomp convert euroc: " << s.imu.size() << " IMU samples, " << s.ots.size()
              << " Vicon poses as 3 virtual markers each, " << s.truth_W_T_O.size()
              << " ground-truth poses\n";
    if (std::isfinite(al.vicon_time_offset_s)) {
      const Eigen::Vector3d p = al.U_T_O.translation();
      std::cout << "  aligned to the ground truth: Vicon time offset " << std::fixed
                << std::setprecision(4) << al.vicon_time_offset_s << " s, U_p_O "
                << std::setprecision(3) << "[" << p.transpose() << "] m (scatter "
                << std::setprecision(2) << 1e3 * al.position_scatter_m << " mm RMS), U_R_O "
                << "scatter " << al.rotation_spread_rad * 180 / M_PI << " deg (median)\n";
    }
    std::cout << "wrote " << a->out << "\n";
  });
  CLI::App* diodem = cmd->add_subcommand("diodem", "A DIODEM segment (marker cluster and its IMU)");
  diodem->add_option("--omc", a->omc, "omc.csv (30 Hz marker positions)")
      ->required()
      ->check(CLI::ExistingFile);
  diodem->add_option("--imu", a->imu, "imu_rigid.csv (40 Hz)")
      ->required()
      ->check(CLI::ExistingFile);
  diodem->add_option("--segment", a->segment, "Segment 1..5")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  diodem->add_option("--out", a->out, "Session folder to write")->required();
  diodem->callback([a]() {
    io::DiodemConversionOptions o;
    o.segment = a->segment;
    io::DiodemInfo info;
    const TrackingSession s = io::ReadDiodem(a->omc, a->imu, o, &info);
    io::WriteSession(a->out, s);
    std::cout << "mocomp convert diodem: segment " << a->segment << ", " << info.imu_samples
              << " IMU samples, " << info.frames << " frames; markers occluded "
              << info.markers_missing << ", filled by the tracker (left out) "
              << info.markers_interpolated
              << "\n  marker geometry from the data; O_T_U, gravity and the time offset still to "
                 "calibrate (mocomp calibrate --target-session)\nwrote "
              << a->out << "\n";
  });
}

void AddEvaluateCommand(CLI::App& app) {
  struct Args {
    std::string session, estimate, out, ekf_config, mode = "tight";
    bool cross_check = false, plots = true, hidden = false;
    double window_s = 0.0, blackout_s = 0.0, single_marker_s = 0.0;
    int hide_every = 5, drop_every = 20;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Score a trajectory against a session's truth, or cross-check the EKF against "
      "the smoother");
  cmd->add_option("--session", a->session, "Session folder")->required();
  cmd->add_option("--estimate", a->estimate, "Trajectory W_T_O (TUM) to score against truth/");
  auto* cross_check = cmd->add_flag(
      "--cross-check", a->cross_check,
      "Run the EKF and the smoother on the session and compare them (no truth needed)");
  cmd->add_option("--window", a->window_s,
                  "Cross-check against the fixed-lag smoother with this "
                  "window (s) instead of the batch")
      ->check(CLI::PositiveNumber)
      ->needs(cross_check);
  cmd->add_option("--ekf-config", a->ekf_config,
                  "Run the EKF with this config.yaml's filter settings instead of the session's "
                  "(the smoother keeps the session's)")
      ->check(CLI::ExistingFile)
      ->needs(cross_check);
  auto* hidden = cmd->add_flag("--hidden-markers", a->hidden,
                               "Score without truth: hide markers (and drop frames) on purpose, "
                               "run the filter and compare its predictions with what the OTS saw");
  cmd->add_option("--hide-every", a->hide_every, "--hidden-markers: one marker of every N-th frame")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->needs(hidden);
  cmd->add_option("--drop-every", a->drop_every,
                  "--hidden-markers: every N-th frame whole (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->needs(hidden);
  auto* blackout =
      cmd->add_option(
             "--blackout", a->blackout_s,
             "--hidden-markers: also the occlusion test, every marker "
             "hidden for S s, a window every 5 s, in 5 replays whose windows start 1 s apart")
          ->check(CLI::Range(1e-3, 4.0))
          ->needs(hidden);
  cmd->add_option(
         "--single-marker", a->single_marker_s,
         "--hidden-markers: also the occlusion test with all but one marker hidden for S s")
      ->check(CLI::Range(1e-3, 4.0))
      ->needs(hidden)
      ->excludes(blackout);
  cmd->add_option("--mode", a->mode, "--hidden-markers: the estimator (tight, loose, ots-only)")
      ->check(CLI::IsMember({"tight", "loose", "ots-only"}))
      ->capture_default_str()
      ->needs(hidden);
  cmd->add_option("--out", a->out, "Folder for evaluation.json and plots (default: beside FILE)");
  cmd->add_flag("!--no-plots", a->plots, "Do not write PNG plots");
  cmd->callback([a]() {
    MOCOMP_THROW_UNLESS(!a->estimate.empty() || a->cross_check || a->hidden,
                        "evaluate: give --estimate FILE.tum, --cross-check or --hidden-markers");
    const TrackingSession session = io::ReadSession(a->session);
    std::string dir = a->out;
    if (dir.empty()) {
      dir = a->estimate.empty() ? a->session
                                : std::filesystem::path(a->estimate).parent_path().string();
    }
    if (dir.empty()) dir = ".";
    std::filesystem::create_directories(dir);
    bool have_series = false;
    nlohmann::json j;
    if (!a->estimate.empty()) {
      MOCOMP_THROW_UNLESS(!session.truth_W_T_O.empty(),
                          a->session << "/truth/target.tum: missing; without truth use "
                                        "--hidden-markers (or --cross-check against the smoother)");
      TrackingEstimate est;
      for (const StampedPose& p : io::ReadTum(a->estimate)) {
        est.t_s.push_back(p.t_s);
        est.W_T_O.push_back(p.T);
      }
      const TrackingEvaluationOptions options;
      const TrackingEvaluation ev = EvaluateTracking(session, est, options);
      // The error over time, for the plot (and for users' own analysis).
      io::CsvWriter series(dir + "/evaluation_series.csv", {"t_s", "error_mm", "error_deg"});
      for (size_t k = 0; k < est.t_s.size(); ++k) {
        Pose truth;
        if (!TruthAt(session.truth_W_T_O, est.t_s[k], &truth, options.truth_max_gap_s)) continue;
        const PoseDistance d = Distance(truth, est.W_T_O[k]);
        series.Row({est.t_s[k], 1e3 * d.translation_m, d.rotation_rad * 180 / M_PI});
      }
      series.Close();
      have_series = true;
      std::cout << "mocomp evaluate: " << a->estimate << " against " << a->session
                << "/truth (after a 2 s start-up)\n";
      PrintStats(std::cout, "outside blackouts", ev.outside_blackout);
      PrintStats(std::cout, "3+ markers", ev.three_plus);
      PrintStats(std::cout, "1-2 markers", ev.one_two);
      PrintStats(std::cout, "  2 markers", ev.two);
      PrintStats(std::cout, "  1 marker", ev.one);
      PrintStats(std::cout, "total blackout", ev.blackout);
      PrintStats(std::cout, "0.2 s after blackout", ev.after_blackout);
      std::cout << "  lag " << std::setprecision(1) << 1e3 * ev.lag_s << " ms\n";
      j.update(ToJson(ev));
    }
    if (a->cross_check) {
      TrackingSession ekf_session = session;
      if (!a->ekf_config.empty()) {
        ekf_session.filter = io::ReadSessionConfig(a->ekf_config);
        ekf_session.filter.ots.rate_hz = session.filter.ots.rate_hz;  // the recording's
      }
      const TrackingEstimate ekf = ReplayTracking(ekf_session, TrackingMode::kTight);
      MOCOMP_THROW_UNLESS(!ekf.t_s.empty(), a->session << ": the EKF never started");
      calib::WindowedSmootherOptions so;
      if (a->window_s > 0.0) so.window_s = a->window_s;
      // With the session's own setup the EKF's estimate is also the smoother's start.
      const calib::SmootherResult sm =
          calib::SmoothSession(session, so, a->ekf_config.empty() ? &ekf : nullptr);
      const calib::CrossCheckResult cc = calib::CrossCheckEkf(ekf, sm, session.filter.O_T_U);
      std::cout << "mocomp evaluate: cross-check of the EKF"
                << (a->ekf_config.empty() ? "" : " (settings of " + a->ekf_config + ")")
                << " against the " << (so.batch() ? "batch smoother" : "window smoother") << "\n";
      PrintStats(std::cout, "EKF - smoother", cc.difference);
      std::cout << "  " << cc.message << "\n";
      for (const auto& [t0, t1] : cc.disagreeing_intervals) {
        if (t1 - t0 >= 0.1) std::cout << "    disagrees " << t0 << " .. " << t1 << " s\n";
      }
      io::CsvWriter nd(dir + "/cross_check.csv", {"t_s", "nd2", "threshold"});
      for (size_t k = 0; k < cc.t_s.size(); ++k) nd.Row({cc.t_s[k], cc.nd2[k], cc.threshold});
      nd.Close();
      have_series = true;
      j["cross_check"] = {{"difference", ToJson(cc.difference)},
                          {"nd2_mean", cc.nd2_mean},
                          {"threshold", cc.threshold},
                          {"disagreeing_fraction", cc.disagreeing_fraction},
                          {"flagged", cc.flagged},
                          {"message", cc.message}};
    }
    if (a->hidden) {
      HiddenMarkerOptions ho;
      ho.hide_every = a->hide_every;
      ho.drop_every = a->drop_every;
      const HiddenMarkerScore hs = ScoreByHiddenMarkers(session, ParseTrackingMode(a->mode), ho);
      std::cout << std::fixed << std::setprecision(3) << "mocomp evaluate: " << a->mode
                << " scored by markers it was not given (after a 2 s start-up)\n  hidden markers "
                   "(one of every "
                << a->hide_every << " frames): RMS " << 1e3 * hs.hidden_rms_m << " mm, max "
                << 1e3 * hs.hidden_max_m << " mm (" << hs.hidden_n << ")\n  dropped frames (every "
                << a->drop_every << "): RMS " << 1e3 * hs.dropped_rms_m << " mm, max "
                << 1e3 * hs.dropped_max_m << " mm (" << hs.dropped_n << " markers)\n"
                << "  (the OTS's own noise is in these: " << 1e3 * session.filter.ots.noise_along_m
                << " mm per axis along the line of sight)\n";
      j["hidden_markers"] = ToJson(hs);
      j["hidden_markers"]["mode"] = a->mode;
      if (a->blackout_s > 0.0 || a->single_marker_s > 0.0) {
        OcclusionTestOptions oo;
        oo.kind = a->blackout_s > 0.0 ? OcclusionTestOptions::Kind::kBlackout
                                      : OcclusionTestOptions::Kind::kSingleMarker;
        oo.window_s = a->blackout_s > 0.0 ? a->blackout_s : a->single_marker_s;
        const OcclusionTestScore os =
            ScoreByOcclusionWindows(session, ParseTrackingMode(a->mode), oo);
        const char* kind = a->blackout_s > 0.0 ? "blackout" : "single-marker";
        std::cout << "  occlusion test (" << kind << " " << oo.window_s << " s, "
                  << os.windows.size() << " windows): RMS " << 1e3 * os.rms_m << " mm, max "
                  << 1e3 * os.max_m << " mm; holding the last pose: RMS " << 1e3 * os.hold_rms_m
                  << " mm, max " << 1e3 * os.hold_max_m << " mm (" << os.n << " markers)\n";
        nlohmann::json& test = j["occlusion_test"] = ToJson(os);
        test["kind"] = kind;
        test["window_s"] = oo.window_s;
        test["period_s"] = oo.period_s;
      }
    }
    const std::string json_path = dir + "/evaluation.json";
    WriteJson(json_path, j);
    std::cout << "wrote " << json_path << "\n";
    if (a->plots && have_series && RunPlotScript("evaluate", dir)) {
      std::cout << "wrote " << dir << "/evaluation.png\n";
    }
  });
}

}  // namespace mocomp::tools
