#ifndef MOCOMP_SIM_CONFIG_RUN_CSV_H_
#define MOCOMP_SIM_CONFIG_RUN_CSV_H_

#include <string>

#include "mocomp/sim/motion_compensation_experiment.h"
#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::sim {

// The time series of a simulated run as CSV, one row per logged sample. Both kinds of run share
// the error and correction columns (err_x_mm ... err_rz_deg: the tool's or marker's position
// error in mm and orientation error in deg as a rotation vector; corr_x_mm ... corr_rz_deg: the
// observer's correction in use), so one script plots either.

// Task space: time, desired and true marker positions (m), the error and correction columns and
// the observer's hold flag (observer_holding).
void WriteTaskSpaceRunCsv(const std::string& path, const TaskSpaceRun& run);

// Motion compensation: time, the target's displacement (mm) and rotation (deg) from its start,
// the error and correction columns and the supervisor's hold flag (holding).
void WriteMotionCompensationRunCsv(const std::string& path, const MotionCompensationRun& run);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_CONFIG_RUN_CSV_H_
