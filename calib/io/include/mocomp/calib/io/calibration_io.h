#ifndef MOCOMP_CALIB_IO_CALIBRATION_IO_H_
#define MOCOMP_CALIB_IO_CALIBRATION_IO_H_

#include <string>

#include "mocomp/calib/pose_pair_calibration.h"
#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/calib/target_calibration.h"
#include "mocomp/calib/time_offset_calibration.h"

namespace mocomp::calib {

// The result (RobotWorldHandEyeSummary::Serialize): W_T_B and H_T_M as poses, their standard
// deviations (mm, deg), the correlation of the 12 parameters, residual RMS and max (mm),
// per-sample residuals with outlier flags, the start, convergence and the warnings.
void WriteCalibrationResult(const std::string& path, const RobotWorldHandEyeSummary& s);

// The target platform (TargetCalibrationSummary::Serialize): the marker geometry in O, O_T_U, W_g
// and the OTS latency with their standard deviations (mm, deg, m/s^2, ms), the marker residual
// RMS and the warnings.
void WriteTargetCalibrationResult(const std::string& path, const TargetCalibrationSummary& s);

// How the pose streams were read: rows with a repeated time stamp merged (MergeRepeatedStamps).
struct PoseStreamsRead {
  int a_poses = 0, b_poses = 0;
  int a_repeated_stamps_merged = 0, b_repeated_stamps_merged = 0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("a_poses", &a_poses);
    a->Visit("b_poses", &b_poses);
    a->Visit("a_repeated_stamps_merged", &a_repeated_stamps_merged);
    a->Visit("b_repeated_stamps_merged", &b_repeated_stamps_merged);
  }
};

// The result of a pose-pair calibration A_i X = Z B_i (PosePairSummary::Serialize) and, when the
// streams were not synchronised, the time offset's keys (TimeOffsetSummary::Serialize, with s as
// its calibration) and how the streams were read.
void WritePosePairResult(const std::string& path, const PosePairSummary& s,
                         const TimeOffsetSummary* time_offset = nullptr,
                         const PoseStreamsRead* streams = nullptr);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_IO_CALIBRATION_IO_H_
