// The `mocomp` command. Errors become one message on stderr and exit code 2.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "calibrate_command.h"
#include "live_commands.h"
#include "predict_command.h"
#include "simulate_command.h"
#include "tracking_commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "mocomp: accurate robotic motion compensation (simulation, estimation, "
      "calibration)"};
  app.set_version_flag("--version", std::string("mocomp ") + MOCOMP_VERSION);
  app.require_subcommand(1);
  mocomp::tools::AddSimulateCommand(app);
  mocomp::tools::AddConfigCommand(app);
  mocomp::tools::AddEstimateCommand(app);
  mocomp::tools::AddCalibrateCommand(app);
  mocomp::tools::AddSmoothCommand(app);
  mocomp::tools::AddEvaluateCommand(app);
  mocomp::tools::AddConvertCommand(app);
  mocomp::tools::AddServeCommand(app);
  mocomp::tools::AddStreamCommand(app);
  mocomp::tools::AddPredictCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "mocomp: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
