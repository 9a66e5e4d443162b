#ifndef MOCOMP_CALIB_IO_TABB_H_
#define MOCOMP_CALIB_IO_TABB_H_

#include <string>

#include "mocomp/calib/pose_pair_calibration.h"

namespace mocomp::calib {

// The Tabb and Ahmad Yousef robot-world/hand-eye data set 1 as shipped with OpenCV's test data
// (shared/data/real/rwhe_tabb_opencv): camera extrinsics A_i (cali.txt), robot poses B_i
// (robot_cali.txt) and the authors' reference X, Z, with A_i X = Z B_i; millimetres in the
// files, metres here. Malformed files throw std::invalid_argument with the file and line.
struct TabbData {
  PosePairProblem pairs;
  Pose X_reference = Pose::Identity();
  Pose Z_reference = Pose::Identity();
};
TabbData ReadTabb(const std::string& dir);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_IO_TABB_H_
