#ifndef MOCOMP_TOOLS_CALIBRATE_COMMAND_H_
#define MOCOMP_TOOLS_CALIBRATE_COMMAND_H_

#include <CLI/CLI.hpp>

#include "mocomp/sim/calibration_experiment.h"

namespace mocomp::tools {

// `mocomp calibrate --session DIR --out FILE.yaml [--holdout F] [--compare-opencv]`
void AddCalibrateCommand(CLI::App& app);

// `mocomp simulate --experiment calibration`: writes DIR/session and DIR/truth.yaml, then
// calibrates it with a held-out fifth and OpenCV's closed forms beside ours.
void RunCalibrationCommand(const sim::CalibrationScenario& scenario, const std::string& out_dir,
                           std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_CALIBRATE_COMMAND_H_
