#ifndef MOCOMP_TOOLS_PREDICT_COMMAND_H_
#define MOCOMP_TOOLS_PREDICT_COMMAND_H_

#include <CLI/CLI.hpp>

namespace mocomp::tools {

// `mocomp predict`: a respiratory trace's positions predicted a horizon ahead (core's
// MotionPredictor), one row per sample instant, from the samples up to it only.
void AddPredictCommand(CLI::App& app);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_PREDICT_COMMAND_H_
