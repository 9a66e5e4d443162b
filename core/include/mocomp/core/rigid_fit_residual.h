#ifndef MOCOMP_CORE_RIGID_FIT_RESIDUAL_H_
#define MOCOMP_CORE_RIGID_FIT_RESIDUAL_H_

#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/point_set_fit.h"

namespace mocomp {

// The weighted squared residual of a frame's own rigid fit to its markers (R^-1 norms, R the
// markers' noise as scaled now), split into its parts across and along the markers' lines of
// sight, with the expectation of each when R is right: the degrees of freedom the fit leaves in
// that direction (they sum to 3 n - 6 for n markers). Without camera centres R is the same in
// every direction and both parts are the whole residual. dof 0: no fit.
//
// Its expectation does not depend on any motion model, which is why covariance matching uses it
// to tell markers noisier than configured from a motion model too stiff (ProcessNoiseScale).
struct MarkerFitResidual {
  double chi2_lateral = 0.0;
  double dof_lateral = 0.0;
  double chi2_along = 0.0;
  double dof_along = 0.0;
};

// The residual of body's rigid fit to markers[0..n) (at most OtsFrame::kMaxMarkers), R being
// noise's covariance with its variances across and along the line of sight scaled by
// lateral_scale and along_scale. The unweighted fit (FitPointSet), then one Gauss-Newton step in
// the markers' weights. dof 0 when fewer than 3 markers or the fit fails. Does not allocate.
MarkerFitResidual RigidFitResidual(const MarkerBody& body, const MarkerObservation* markers,
                                   int n, double quality_min, const MarkerNoiseModel& noise,
                                   double lateral_scale, double along_scale);

}  // namespace mocomp

#endif  // MOCOMP_CORE_RIGID_FIT_RESIDUAL_H_
