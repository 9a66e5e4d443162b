#ifndef MOCOMP_TOOLS_LIVE_SIMULATE_REPORT_H_
#define MOCOMP_TOOLS_LIVE_SIMULATE_REPORT_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "mocomp/sim/motion_compensation_experiment.h"

namespace mocomp::tools {

// `mocomp simulate --live HOST:PORT`: the main job's simulated robot and target against a
// `mocomp serve --compensate` in lockstep, beside the same run in this process with one command
// per IMU sample (its twin: the figures must agree) and with one per robot cycle (the main job),
// on seeds seed..seed+K-1 in one mode (the server's). Writes out_dir/live_summary.json.
void RunLiveMotionCompensationCommand(const sim::MotionCompensationOptions& options,
                                      CompensationMode mode, uint64_t seed, int num_seeds,
                                      const std::string& host, int port, const std::string& out_dir,
                                      std::ostream& out);

// `mocomp simulate --server-config OUT.yaml`: the config.yaml with which `mocomp serve
// --compensate` runs the target side of this scenario as `simulate --live` expects it.
void WriteLiveServerConfig(const sim::MotionCompensationOptions& options, CompensationMode mode,
                           const std::string& path, std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_LIVE_SIMULATE_REPORT_H_
