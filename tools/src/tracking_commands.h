#ifndef MOCOMP_TOOLS_TRACKING_COMMANDS_H_
#define MOCOMP_TOOLS_TRACKING_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace mocomp::tools {

// `mocomp estimate --session DIR --out FILE.tum [--mode tight|loose|ots-only]`
void AddEstimateCommand(CLI::App& app);

// `mocomp smooth --session DIR --out FILE.tum [--window S | --batch]`
void AddSmoothCommand(CLI::App& app);

// `mocomp convert euroc --in DIR --out SESSION`
void AddConvertCommand(CLI::App& app);

// `mocomp evaluate --session DIR [--estimate FILE.tum] [--cross-check [--window S]
//  [--ekf-config FILE.yaml]] [--out DIR] [--no-plots]`
void AddEvaluateCommand(CLI::App& app);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_TRACKING_COMMANDS_H_
