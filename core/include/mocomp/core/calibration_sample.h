#ifndef MOCOMP_CORE_CALIBRATION_SAMPLE_H_
#define MOCOMP_CORE_CALIBRATION_SAMPLE_H_

#include <vector>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_setup.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp {

// One robot configuration of a calibration session (DESIGN.md section 5, samples.csv and
// ots.csv): the link-side joint positions and the OTS markers of the robot's marker body M.
struct CalibrationSample {
  JointVector q;
  std::vector<MarkerObservation> markers;
};

// A calibration session in memory (what a calibration session folder holds): the arm's
// kinematics (Bk = B), the robot body's marker geometry in M, the samples, and the tracker
// (its per-marker noise and quality threshold weigh and select the markers; the robot is at
// rest at each sample, so its latency plays no part).
struct CalibrationSession {
  std::vector<DhJoint> chain;
  MarkerBody robot_markers;
  std::vector<CalibrationSample> samples;
  OtsSetup ots;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_CALIBRATION_SAMPLE_H_
