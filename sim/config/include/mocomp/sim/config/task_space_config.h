#ifndef MOCOMP_SIM_CONFIG_TASK_SPACE_CONFIG_H_
#define MOCOMP_SIM_CONFIG_TASK_SPACE_CONFIG_H_

#include <string>

#include "mocomp/core/frames.h"
#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::sim {

// YAML configuration of mocomp (DESIGN.md section 5 keys, plus the arm model, the controllers
// and the experiment). Every key is optional: what a file leaves out keeps its default. A key
// that mocomp does not know is an error, so that a typo never silently keeps a default.
// Errors throw std::invalid_argument as "FILE:LINE: problem".
//
// Angles in files are in degrees (`*_deg`), lengths in metres, poses are
// {translation: [x, y, z], rotation_xyzw: [x, y, z, w]}.

// Reads a task-space experiment configuration over `defaults`.
TaskSpaceExperimentOptions LoadTaskSpaceConfig(
    const std::string& path,
    const TaskSpaceExperimentOptions& defaults = TaskSpaceExperimentOptions());

// The same from YAML text; `name` is used in error messages in place of a file name.
TaskSpaceExperimentOptions ParseTaskSpaceConfig(
    const std::string& yaml_text, const std::string& name,
    const TaskSpaceExperimentOptions& defaults = TaskSpaceExperimentOptions());

// The whole configuration as YAML, every key written: `mocomp config` prints the defaults.
std::string DumpTaskSpaceConfig(const TaskSpaceExperimentOptions& options);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_CONFIG_TASK_SPACE_CONFIG_H_
