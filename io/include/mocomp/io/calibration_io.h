#ifndef MOCOMP_IO_CALIBRATION_IO_H_
#define MOCOMP_IO_CALIBRATION_IO_H_

#include <string>

#include "mocomp/calib/robot_world_hand_eye.h"

namespace mocomp::io {

// Calibration sessions (DESIGN.md section 5): config.yaml (robot: default or an arm file,
// bodies.robot.markers, ots noise and cameras), samples.csv (sample,q1..q7, link side, rad) and
// ots.csv (sample,body,marker,x,y,z,quality). Malformed files throw std::invalid_argument with
// the file, line and problem; an ots.csv row for a sample that samples.csv lacks is an error.
CalibrationSession ReadCalibrationSession(const std::string& dir);
void WriteCalibrationSession(const std::string& dir, const CalibrationSession& p);

// The result: W_T_B and H_T_M as poses, their standard deviations (mm, deg), the correlation of
// the 12 parameters, residual RMS and max (mm), per-sample residuals with outlier flags, the
// start, convergence and the warnings.
void WriteCalibrationResult(const std::string& path, const calib::RobotWorldHandEyeSummary& s);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_CALIBRATION_IO_H_
