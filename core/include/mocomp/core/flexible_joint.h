#ifndef MOCOMP_CORE_FLEXIBLE_JOINT_H_
#define MOCOMP_CORE_FLEXIBLE_JOINT_H_

#include "mocomp/core/frames.h"

namespace mocomp {

// Link-side joint position of a flexible (series-elastic) joint, paper eq. (8) as corrected in
// DESIGN.md: the joint deflects by tau / K, so q = theta - K^-1 tau.
//   theta          motor position (rad), scaled to the link side
//   tau            joint torque measured by the torque sensor (N*m)
//   stiffness      K per joint (N*m/rad), positive
inline JointVector LinkPosition(const JointVector& theta, const JointVector& tau,
                                const JointVector& stiffness) {
  return theta - tau.cwiseQuotient(stiffness);
}

}  // namespace mocomp

#endif  // MOCOMP_CORE_FLEXIBLE_JOINT_H_
