#ifndef MOCOMP_CORE_CALIBRATION_SAMPLE_H_
#define MOCOMP_CORE_CALIBRATION_SAMPLE_H_

#include <vector>

#include "mocomp/core/frames.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp {

// One robot configuration of a calibration session (DESIGN.md section 5, samples.csv and
// ots.csv): the link-side joint positions and the OTS markers of the robot's marker body M.
struct CalibrationSample {
  JointVector q;
  std::vector<MarkerObservation> markers;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_CALIBRATION_SAMPLE_H_
