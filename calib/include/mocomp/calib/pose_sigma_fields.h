#ifndef MOCOMP_CALIB_POSE_SIGMA_FIELDS_H_
#define MOCOMP_CALIB_POSE_SIGMA_FIELDS_H_

#include <Eigen/Core>

#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"

namespace mocomp::calib {

// A pose's 1-sigma [x, y, z (m); rotation about x, y, z (rad)] as a result shows it:
// {translation_mm: [x, y, z], rotation_deg: [x, y, z]}. Visit("sigma_X", &PoseSigmaFields{...}).
struct PoseSigmaFields {
  Vector6d* sigma;

  template <class Archive>
  void Serialize(Archive* a) {
    Eigen::Vector3d translation = sigma->head<3>(), rotation = sigma->tail<3>();
    a->Visit("translation_mm", &translation, kMmPerM);
    a->Visit("rotation_deg", &rotation, kDegPerRad);
    sigma->head<3>() = translation;
    sigma->tail<3>() = rotation;
  }
};

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_POSE_SIGMA_FIELDS_H_
