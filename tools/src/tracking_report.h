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
// and writes out_dir/summary.json and the estimates of the first seed (TUM and CSV). With
// `smoother`, also the batch and the 1 s window smoother, and the cross-check of the EKF against
// the batch: with the session's settings, with marker 0 moved by 3 mm and with the gyro noise
// divided by ten.
void RunTrackingCommand(const sim::TrackingScenario& scenario, uint64_t seed, int num_seeds,
                        const std::string& out_dir, bool plots, bool smoother, std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_TRACKING_REPORT_H_
