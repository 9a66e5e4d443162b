// The marker calibration's result as its file and dict list it.
#include <algorithm>

#include "mocomp/calib/robot_world_hand_eye.h"

namespace mocomp::calib {

std::vector<JointCorrection> RobotWorldHandEyeSummary::JointCorrections() const {
  std::vector<JointCorrection> joints;
  for (Eigen::Index i = 0; 4 * i + 3 < dh_correction.size(); ++i) {
    const auto c = dh_correction.segment<4>(4 * i), sd = sigma_dh_correction.segment<4>(4 * i);
    joints.push_back(
        {static_cast<int>(i) + 1, {c[0], c[1], c[2], c[3]}, {sd[0], sd[1], sd[2], sd[3]}});
  }
  return joints;
}

std::vector<SampleResidual> RobotWorldHandEyeSummary::SampleResiduals() const {
  std::vector<SampleResidual> samples;
  for (size_t i = 0; i < sample_rms_m.size(); ++i) {
    const int k = static_cast<int>(i);
    const bool outlier =
        std::find(outlier_samples.begin(), outlier_samples.end(), k) != outlier_samples.end();
    samples.push_back({k, sample_rms_m[i], outlier});
  }
  return samples;
}

}  // namespace mocomp::calib
