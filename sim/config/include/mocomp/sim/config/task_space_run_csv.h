#ifndef MOCOMP_SIM_CONFIG_TASK_SPACE_RUN_CSV_H_
#define MOCOMP_SIM_CONFIG_TASK_SPACE_RUN_CSV_H_

#include <string>

#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::sim {

// One task-space run as CSV: time, desired and true marker positions (m), position error (mm),
// orientation error (deg, rotation vector), the correction in use (mm, deg) and the observer's
// hold flag.
void WriteTaskSpaceRunCsv(const std::string& path, const TaskSpaceRun& run);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_CONFIG_TASK_SPACE_RUN_CSV_H_
