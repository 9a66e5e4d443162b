#ifndef MOCOMP_TOOLS_SUGGEST_POSES_H_
#define MOCOMP_TOOLS_SUGGEST_POSES_H_

#include <ostream>
#include <string>
#include <vector>

#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/core/calibration_sample.h"

namespace mocomp::tools {

// Which configurations to take next (--suggest): candidates from a file in samples.csv's format,
// else sampled inside the joints' range over the session (where the tracker saw the body)
// widened by `margin_rad`, or inside the joint limits, and a workspace box in Bk when given.
struct SuggestArgs {
  int count = 0;
  std::string candidates, out;
  int sample = 2000;
  std::string range = "session";
  double margin_rad = 0.1;
  std::vector<double> workspace;  // x0 y0 z0 x1 y1 z1 (m, Bk)
};

// Prints the suggestions for the registration `s` of `p` and writes them when asked. The
// kinematic corrections of --kinematics are not part of the design: it is the registration's.
void SuggestNextPoses(const CalibrationSession& p, const calib::RobotWorldHandEyeSummary& s,
                      const SuggestArgs& a, std::ostream& out);

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_SUGGEST_POSES_H_
