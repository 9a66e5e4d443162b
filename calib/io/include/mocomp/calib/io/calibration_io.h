#ifndef MOCOMP_CALIB_IO_CALIBRATION_IO_H_
#define MOCOMP_CALIB_IO_CALIBRATION_IO_H_

#include <string>

#include "mocomp/calib/pose_pair_calibration.h"
#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/calib/target_calibration.h"
#include "mocomp/calib/time_offset_calibration.h"

namespace mocomp::calib {

// The result: W_T_B and H_T_M as poses, their standard deviations (mm, deg), the correlation of
// the 12 parameters, residual RMS and max (mm), per-sample residuals with outlier flags, the
// start, convergence and the warnings.
void WriteCalibrationResult(const std::string& path, const RobotWorldHandEyeSummary& s);

// The target platform: the marker geometry in O, O_T_U, W_g and the OTS latency with their
// standard deviations (mm, deg, m/s^2, ms), the marker residual RMS and the warnings.
void WriteTargetCalibrationResult(const std::string& path, const TargetCalibrationSummary& s);

// The result of a pose-pair calibration A_i X = Z B_i: X and Z as poses, residual RMS (mm, deg),
// the outlier pairs and, when the streams were not synchronised, the time offset (s) and its
// standard deviation.
// How the pose streams were read: rows with a repeated time stamp merged (MergeRepeatedStamps).
struct PoseStreamsRead {
  int a_poses = 0, b_poses = 0;
  int a_repeated_stamps_merged = 0, b_repeated_stamps_merged = 0;
};
void WritePosePairResult(const std::string& path, const PosePairSummary& s,
                         const TimeOffsetSummary* time_offset = nullptr,
                         const PoseStreamsRead* streams = nullptr);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_IO_CALIBRATION_IO_H_
