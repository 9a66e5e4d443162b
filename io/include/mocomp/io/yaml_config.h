#ifndef MOCOMP_IO_YAML_CONFIG_H_
#define MOCOMP_IO_YAML_CONFIG_H_

#include <string>

#include "mocomp/core/frames.h"
#include "mocomp/sim/arm_model.h"
#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::io {

// YAML configuration of mocomp (DESIGN.md section 5 keys, plus the arm model, the controllers
// and the experiment). Every key is optional: what a file leaves out keeps its default. A key
// that mocomp does not know is an error, so that a typo never silently keeps a default.
// Errors throw std::invalid_argument as "FILE:LINE: problem".
//
// Angles in files are in degrees (`*_deg`), lengths in metres, poses are
// {translation: [x, y, z], rotation_xyzw: [x, y, z, w]}.

// Reads a task-space experiment configuration over `defaults`.
sim::TaskSpaceExperimentOptions LoadTaskSpaceConfig(
    const std::string& path,
    const sim::TaskSpaceExperimentOptions& defaults = sim::TaskSpaceExperimentOptions());

// The same from YAML text; `name` is used in error messages in place of a file name.
sim::TaskSpaceExperimentOptions ParseTaskSpaceConfig(
    const std::string& yaml_text, const std::string& name,
    const sim::TaskSpaceExperimentOptions& defaults = sim::TaskSpaceExperimentOptions());

// The whole configuration as YAML, every key written: `mocomp config` prints the defaults.
std::string DumpTaskSpaceConfig(const sim::TaskSpaceExperimentOptions& options);

// An arm model file (the `arm:` section on its own, as `robot: PATH` refers to).
sim::ArmModel LoadArmModel(const std::string& path);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_YAML_CONFIG_H_
