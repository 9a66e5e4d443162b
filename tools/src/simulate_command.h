#ifndef MOCOMP_TOOLS_SIMULATE_COMMAND_H_
#define MOCOMP_TOOLS_SIMULATE_COMMAND_H_

#include <CLI/CLI.hpp>

namespace mocomp::tools {

// `mocomp simulate [--experiment NAME] [--seed N] [--seeds K] [--config FILE] [--out DIR]`.
void AddSimulateCommand(CLI::App& app);

// `mocomp config [--experiment NAME] [--config FILE]`: prints the full configuration.
void AddConfigCommand(CLI::App& app);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_SIMULATE_COMMAND_H_
