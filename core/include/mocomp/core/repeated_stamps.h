#ifndef MOCOMP_CORE_REPEATED_STAMPS_H_
#define MOCOMP_CORE_REPEATED_STAMPS_H_

#include <vector>

#include "mocomp/core/tracking_session.h"

namespace mocomp {

// Pose streams printed at a fixed resolution (a Vicon CSV at 10 ms) carry consecutive rows with
// the same time stamp and different poses: both are data, from within one resolution step.
// Each run of equal stamps becomes one pose at that stamp, the mean of the run (translation
// averaged, rotation averaged on SO(3) about the first). Returns how many rows were merged
// away; *poses keeps its order otherwise (a time that goes back is left for the caller).
int MergeRepeatedStamps(std::vector<StampedPose>* poses);

}  // namespace mocomp

#endif  // MOCOMP_CORE_REPEATED_STAMPS_H_
