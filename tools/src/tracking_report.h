#ifndef MOCOMP_TOOLS_TRACKING_REPORT_H_
#define MOCOMP_TOOLS_TRACKING_REPORT_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::tools {

// `mocomp simulate --experiment tracking`: simulates the session of seeds seed..seed+K-1, writes
// the first one as a session folder (out_dir/session), runs the tightly and loosely coupled
// EKFs and the OTS-only baseline on each, prints the comparison (median and worst over seeds)
// and writes out_dir/summary.json and the estimates of the first seed (TUM and CSV).
void RunTrackingCommand(const sim::TrackingScenario& scenario, uint64_t seed, int num_seeds,
                        const std::string& out_dir, bool plots, std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_TRACKING_REPORT_H_
