#ifndef MOCOMP_SIM_CONFIG_SCENARIO_CONFIG_H_
#define MOCOMP_SIM_CONFIG_SCENARIO_CONFIG_H_

#include <string>
#include "mocomp/sim/motion_compensation_experiment.h"

namespace mocomp::sim {

// A motion-compensation scenario file (config/scenarios/*.yaml): the target's motion (hand-held,
// or a recorded breathing trace), its occlusions and test events, the virtual tool and the
// compensator. Every key is optional over `defaults`; unknown keys and bad values throw
// std::invalid_argument as "FILE:LINE: problem". Paths are relative to the file.
MotionCompensationOptions LoadMotionCompensationScenario(
    const std::string& path,
    const MotionCompensationOptions& defaults = MotionCompensationOptions());
}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_CONFIG_SCENARIO_CONFIG_H_
