#include "simulate_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "calibrate_command.h"
#include "live_simulate_report.h"
#include "mocomp/core/check.h"
#include "mocomp/net/igtl_client.h"
#include "mocomp/sim/config/scenario_config.h"
#include "mocomp/sim/config/task_space_config.h"
#include "mocomp/sim/simulate_overrides.h"
#include "motion_compensation_report.h"
#include "task_space_report.h"
#include "tracking_report.h"

namespace mocomp::tools {
namespace {

struct SimulateArgs {
  std::string experiment = "motion-comp";
  std::string config;
  std::string scenario;
  std::string out = "results";
  uint64_t seed = 1;
  int seeds = 1;
  bool plots = true;
  bool smoother = false;
  bool kinematic_error = false;
  int samples = 0;
  // --acceleration-model, --jerk-density, --snap-density, --accel-noise-density, --ots-latency.
  sim::SimulateOverrides overrides;
  std::string live;           // HOST:PORT of a `mocomp serve --compensate`
  std::string server_config;  // write the config.yaml of such a server, and stop
  std::string mode = "predictive";
  bool command_per_imu = false;
};

sim::TaskSpaceExperimentOptions TaskSpaceOptions(const std::string& config) {
  return config.empty() ? sim::TaskSpaceExperimentOptions() : sim::LoadTaskSpaceConfig(config);
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a simulated experiment");
  cmd->add_option("--experiment", args->experiment, "Experiment to run")
      ->check(CLI::IsMember({"motion-comp", "task-space", "tracking", "calibration"}))
      ->capture_default_str();
  cmd->add_option("--config", args->config, "YAML configuration over the defaults")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenario", args->scenario,
                  "motion-comp: a scenario file (config/scenarios/*.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  CLI::Option* seed_option =
      cmd->add_option("--seed", args->seed, "Seed of the first run (default: the config's, 1)");
  cmd->add_option("--seeds", args->seeds,
                  "motion-comp, task-space, tracking: number of seeds (seed, seed+1, ...): "
                  "median and worst")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("!--no-plots", args->plots, "Do not write PNG plots");
  cmd->add_flag("--smoother", args->smoother,
                "tracking: also run the batch and the 1 s window smoother and the EKF "
                "cross-checks (correct, a marker 3 mm off, gyro noise / 10)");
  cmd->add_flag("--kinematic-error", args->kinematic_error,
                "calibration: the true arm has DH and joint-offset errors (0.5 mm, 0.05 deg); "
                "the kinematic corrections are estimated too");
  cmd->add_option("--samples", args->samples,
                  "calibration: number of samples, 80 % calibrate and 20 % are held out "
                  "(default 40, or 100 with --kinematic-error)")
      ->check(CLI::Range(5, 100000));
  cmd->add_option("--acceleration-model", args->overrides.acceleration_model,
                  "motion-comp, tracking: the EKF's use of the accelerometer, the paper's input or "
                  "a measurement of an acceleration state, alone (white-jerk prior) or with a "
                  "jerk state (white-snap prior) (default: the scenario's)")
      ->check(CLI::IsMember({"imu-input", "acceleration-state", "jerk-state"}));
  cmd->add_option("--jerk-density", args->overrides.jerk_density,
                  "motion-comp, tracking: the acceleration state's white-jerk prior, "
                  "m/s^3/sqrt(Hz) (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--snap-density", args->overrides.snap_density,
                  "motion-comp, tracking: the jerk state's white-snap prior, m/s^4/sqrt(Hz) "
                  "(default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--motion-bank", args->overrides.motion_bank,
                  "motion-comp, tracking: a bank of motion priors weighed online instead of one "
                  "model (imu-input, acceleration-state:J, jerk-state:S; default: the scenario's)");
  cmd->add_option("--process-noise-time-constant", args->overrides.process_noise_time_constant_s,
                  "motion-comp, tracking: the time constant with which the filter's process "
                  "noise follows the frames' NIS, s (covariance matching; 0: off; default: the "
                  "scenario's, off)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--accel-noise-density", args->overrides.accel_noise_density,
                  "motion-comp, tracking: the target IMU's accelerometer white noise, "
                  "m/s^2/sqrt(Hz) (default 0.02, DESIGN.md section 7)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--ots-latency", args->overrides.ots_latency_s,
                  "motion-comp, tracking, task-space: the OTS latency, s (default 0.030, or the "
                  "config's); tracking also below 0: the tracker's clock ahead of the IMU's")
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--live", args->live,
                  "motion-comp: run the target side (EKF and compensator) in a `mocomp serve "
                  "--compensate` at HOST:PORT, in lockstep, beside the same run in this process")
      ->group("Live");
  cmd->add_option("--server-config", args->server_config,
                  "motion-comp: write the config.yaml of the server that --live expects for "
                  "this scenario and mode, and stop")
      ->group("Live");
  CLI::Option* mode_option =
      cmd->add_option("--mode", args->mode, "--live, --server-config: the compensator's mode")
          ->check(CLI::IsMember({"paper", "predictive"}))
          ->capture_default_str()
          ->group("Live");
  cmd->add_flag("--command-per-imu", args->command_per_imu,
                "motion-comp: one command per IMU sample (the live service's rate), the robot "
                "extrapolating between them, instead of one per robot cycle");
  cmd->callback([args, seed_option, mode_option]() {
    const bool live = !args->live.empty() || !args->server_config.empty();
    MOCOMP_THROW_UNLESS(!live || args->experiment == "motion-comp",
                        "--live and --server-config are for --experiment motion-comp");
    MOCOMP_THROW_UNLESS(live || !mode_option->count(),
                        "--mode is for --live and --server-config (the table runs both modes)");
    MOCOMP_THROW_UNLESS(!args->command_per_imu || (args->experiment == "motion-comp" && !live),
                        "--command-per-imu is for --experiment motion-comp without --live");
    MOCOMP_THROW_UNLESS(!args->smoother || args->experiment == "tracking",
                        "--smoother is for --experiment tracking");
    MOCOMP_THROW_UNLESS(
        (!args->kinematic_error && args->samples == 0) || args->experiment == "calibration",
        "--kinematic-error and --samples are for --experiment calibration");
    MOCOMP_THROW_UNLESS(
        (args->overrides.acceleration_model.empty() && args->overrides.jerk_density == 0.0 &&
         args->overrides.snap_density == 0.0 && args->overrides.motion_bank.empty() &&
         std::isnan(args->overrides.process_noise_time_constant_s)) ||
            args->experiment == "motion-comp" || args->experiment == "tracking",
        "--acceleration-model, --jerk-density, --snap-density, --motion-bank and "
        "--process-noise-time-constant are for --experiment motion-comp and tracking");
    MOCOMP_THROW_UNLESS(args->overrides.accel_noise_density == 0.0 ||
                            args->experiment == "motion-comp" || args->experiment == "tracking",
                        "--accel-noise-density is for --experiment motion-comp and tracking");
    const bool latency_given = !std::isnan(args->overrides.ots_latency_s);
    MOCOMP_THROW_UNLESS(!latency_given || args->experiment != "calibration",
                        "--ots-latency is not read by --experiment calibration (static samples)");
    // The robot's OTS feeds the observer, whose robot-state history cannot look ahead.
    MOCOMP_THROW_UNLESS(
        !latency_given || args->overrides.ots_latency_s >= 0.0 || args->experiment == "tracking",
        "--ots-latency below 0 (a tracker clock ahead of the IMU's) is for "
        "--experiment tracking; the robot's OTS has a latency >= 0");
    std::filesystem::create_directories(args->out);
    if (args->experiment == "motion-comp") {
      // The configuration's robot side (arm, controllers, OTS of the robot, observer, IK,
      // kinematic errors) applies; its task_space section does not.
      sim::MotionCompensationOptions options;
      if (!args->config.empty()) {
        const sim::TaskSpaceExperimentOptions robot = TaskSpaceOptions(args->config);
        options.scenario.robot = robot.scenario;
        options.controller = robot.controller;
        options.scenario.seed = robot.seed;
      }
      if (!args->scenario.empty()) {
        options = sim::LoadMotionCompensationScenario(args->scenario, options);
      }
      args->overrides.ApplyTo(&options.scenario);
      const uint64_t seed = seed_option->count() ? args->seed : options.scenario.seed;
      const CompensationMode mode = ParseCompensationMode(args->mode);
      if (!args->server_config.empty()) {
        options.scenario.seed = seed;
        WriteLiveServerConfig(options, mode, args->server_config, std::cout);
        return;
      }
      if (!args->live.empty()) {
        std::string host;
        int port = 0;
        net::ParseHostPort(args->live, &host, &port);
        RunLiveMotionCompensationCommand(options, mode, seed, args->seeds, host, port, args->out,
                                         std::cout);
        return;
      }
      options.command_per_imu_sample = args->command_per_imu;
      RunMotionCompensationCommand(options, seed, args->seeds, args->out, args->plots, std::cout);
      return;
    }
    MOCOMP_THROW_UNLESS(args->scenario.empty(), "--scenario is for --experiment motion-comp");
    if (args->experiment == "calibration") {
      MOCOMP_THROW_UNLESS(args->seeds == 1,
                          "--seeds is not read by --experiment calibration (one run, --seed N)");
      sim::CalibrationScenario scenario;
      if (!args->config.empty()) scenario.robot = TaskSpaceOptions(args->config).scenario;
      if (seed_option->count()) scenario.seed = args->seed;
      scenario.kinematic_error = args->kinematic_error;
      if (args->kinematic_error) scenario.num_samples = 100;
      if (args->samples > 0) scenario.num_samples = args->samples;
      RunCalibrationCommand(scenario, args->out, std::cout);
      return;
    }
    if (args->experiment == "tracking") {
      MOCOMP_THROW_UNLESS(args->config.empty(),
                          "--config is not read by the tracking experiment yet");
      sim::TrackingScenario scenario = sim::TrackingScenario::Default();
      args->overrides.ApplyTo(&scenario);
      const uint64_t seed = seed_option->count() ? args->seed : scenario.seed;
      RunTrackingCommand(scenario, seed, args->seeds, args->out, args->plots, args->smoother,
                         std::cout);
      return;
    }
    sim::TaskSpaceExperimentOptions options = TaskSpaceOptions(args->config);
    if (latency_given) options.scenario.ots.latency_s = args->overrides.ots_latency_s;
    const uint64_t seed = seed_option->count() ? args->seed : options.seed;
    RunTaskSpaceCommand(options, seed, args->seeds, args->out, args->plots, std::cout);
  });
}

void AddConfigCommand(CLI::App& app) {
  auto config = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("config", "Print the full configuration (the defaults, or a file's)");
  cmd->add_option("--config", *config, "YAML configuration over the defaults")
      ->check(CLI::ExistingFile);
  cmd->callback([config]() { std::cout << sim::DumpTaskSpaceConfig(TaskSpaceOptions(*config)); });
}

}  // namespace mocomp::tools
