#ifndef MOCOMP_TOOLS_TASK_SPACE_REPORT_H_
#define MOCOMP_TOOLS_TASK_SPACE_REPORT_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::tools {

// Runs the task-space experiment for seeds seed .. seed+num_seeds-1, prints the table beside
// the paper's figures, and writes out_dir/summary.json, the time series of the first seed
// (CSV) and, when plots is true, the PNG figures (Python, matplotlib).
void RunTaskSpaceCommand(const sim::TaskSpaceExperimentOptions& options, uint64_t seed,
                         int num_seeds, const std::string& out_dir, bool plots,
                         std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_TASK_SPACE_REPORT_H_
