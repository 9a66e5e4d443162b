#ifndef MOCOMP_IO_SESSION_IO_H_
#define MOCOMP_IO_SESSION_IO_H_

#include <string>
#include <vector>

#include "mocomp/core/tracking_session.h"

namespace mocomp::io {

// Session folders (DESIGN.md section 5): config.yaml, imu.csv (t_ns,wx,wy,wz,ax,ay,az),
// ots.csv (t_ns,body,marker,x,y,z,quality; receive time, one row per seen marker) and, from the
// simulator, truth/target.tum (W_T_O).
//
// Reading: a malformed file (missing, wrong header, wrong column count, a value that is not a
// number) throws std::invalid_argument naming the file, the line and the problem. NaN values and
// time stamps out of order are passed on: the estimator counts and drops them. Rows of other
// bodies than `target` in ots.csv are skipped.
// read_truth = false skips truth/ (the estimator does not need it).
TrackingSession ReadSession(const std::string& dir, bool read_truth = true);
void WriteSession(const std::string& dir, const TrackingSession& session);

// The filter of a recording, and of a session whose config.yaml does not choose one: the EKF's
// defaults with its process and marker noise matched to the innovations (process_noise with a
// 0.05 s time constant), since neither how a recording moves nor how noisy its tracker is is
// known in advance (docs/tracking.md: the measurements behind it). The converters start from
// it; the simulator's sessions say what they use.
OtsImuEkfOptions RecordingFilterOptions();

// The filter setup of a session from its config.yaml (also used on its own by converters);
// what the file leaves out is RecordingFilterOptions()'s.
OtsImuEkfOptions ReadSessionConfig(const std::string& path);
// Writes a config.yaml that ReadSessionConfig reads back, with the compensator's sections for
// `mocomp serve --compensate` when `compensator` is given (compensator_config.h).
struct CompensatorConfig;
void WriteSessionConfig(const std::string& path, const OtsImuEkfOptions& filter,
                        const CompensatorConfig* compensator = nullptr);

// TUM trajectories: "t x y z qx qy qz qw" per line, seconds, '#' comments. The reader also
// takes the same columns separated by commas (pose streams of other tools, e.g. the ETH
// hand-eye data sets).
void WriteTum(const std::string& path, const std::vector<double>& t_s, const std::vector<Pose>& T);
std::vector<StampedPose> ReadTum(const std::string& path);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_SESSION_IO_H_
