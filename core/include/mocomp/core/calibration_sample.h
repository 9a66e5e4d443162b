#ifndef MOCOMP_CORE_CALIBRATION_SAMPLE_H_
#define MOCOMP_CORE_CALIBRATION_SAMPLE_H_

#include <vector>

#include "mocomp/core/frames.h"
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
// kinematics (Bk = B), the robot body's marker geometry in M, the samples, and the tracker's
// per-marker noise (1 sigma, m), larger along the line of sight from the mean of the camera
// centres when they are known, else noise_along in every direction.
struct CalibrationSession {
  std::vector<DhJoint> chain;
  MarkerBody robot_markers;
  std::vector<CalibrationSample> samples;
  double noise_lateral_m = 1e-4;
  double noise_along_m = 3e-4;
  std::vector<Eigen::Vector3d> W_cameras;
  double quality_min = 0.5;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_CALIBRATION_SAMPLE_H_
