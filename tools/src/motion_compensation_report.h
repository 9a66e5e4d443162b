#ifndef MOCOMP_TOOLS_MOTION_COMPENSATION_REPORT_H_
#define MOCOMP_TOOLS_MOTION_COMPENSATION_REPORT_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "mocomp/sim/motion_compensation_experiment.h"

namespace mocomp::tools {

// `mocomp simulate` (the main job, experiment motion-comp): both modes on seeds
// seed..seed+K-1, the table beside the paper's figures, out_dir/summary.json, the time series
// of the first seed (CSV) and the Fig. 6 style plots.
void RunMotionCompensationCommand(const sim::MotionCompensationOptions& options, uint64_t seed,
                                  int num_seeds, const std::string& out_dir, bool plots,
                                  std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_MOTION_COMPENSATION_REPORT_H_
