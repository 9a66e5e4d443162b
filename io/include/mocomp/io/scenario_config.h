#ifndef MOCOMP_IO_SCENARIO_CONFIG_H_
#define MOCOMP_IO_SCENARIO_CONFIG_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/sim/motion_compensation_experiment.h"

namespace mocomp::io {

// A motion-compensation scenario file (config/scenarios/*.yaml): the target's motion (hand-held,
// or a recorded breathing trace), its occlusions and test events, the virtual tool and the
// compensator. Every key is optional over `defaults`; unknown keys and bad values throw
// std::invalid_argument as "FILE:LINE: problem". Paths are relative to the file.
sim::MotionCompensationOptions LoadMotionCompensationScenario(
    const std::string& path,
    const sim::MotionCompensationOptions& defaults = sim::MotionCompensationOptions());

// A respiratory trace of Krilavicius et al. (shared/data/real/resp_krilavicius_extmarkers):
// ';'-separated with decimal commas, "Frame";"Timestamp";"x";"y";"z" in mm, a terminator line of
// zeros. Time comes from the frame counter (60 per second), since some time stamps are corrupt.
struct Trace {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> p_m;
};
Trace ReadRespiratoryTrace(const std::string& path);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_SCENARIO_CONFIG_H_
