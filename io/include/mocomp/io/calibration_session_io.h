#ifndef MOCOMP_IO_CALIBRATION_SESSION_IO_H_
#define MOCOMP_IO_CALIBRATION_SESSION_IO_H_

#include <string>
#include <vector>

#include "mocomp/core/calibration_sample.h"

namespace mocomp::io {

// Calibration sessions (DESIGN.md section 5): config.yaml (robot: default or an arm file,
// bodies.robot.markers, ots noise and cameras), samples.csv (sample,q1..q7, link side, rad) and
// ots.csv (sample,body,marker,x,y,z,quality). Malformed files throw std::invalid_argument with
// the file, line and problem; an ots.csv row for a sample that samples.csv lacks is an error.
CalibrationSession ReadCalibrationSession(const std::string& dir);
void WriteCalibrationSession(const std::string& dir, const CalibrationSession& p);

// Joint configurations in samples.csv's format (sample,q1..qN, link side, rad), e.g. the
// candidates of `mocomp calibrate --suggest` and its suggestions; `ids` gets the sample column.
// Malformed rows throw std::invalid_argument with the file and line.
std::vector<JointVector> ReadJointConfigurations(const std::string& path, int num_joints,
                                                 std::vector<int>* ids = nullptr);
void WriteJointConfigurations(const std::string& path, const std::vector<JointVector>& q);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_CALIBRATION_SESSION_IO_H_
