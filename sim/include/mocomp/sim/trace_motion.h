#ifndef MOCOMP_SIM_TRACE_MOTION_H_
#define MOCOMP_SIM_TRACE_MOTION_H_

#include <vector>

#include <Eigen/Core>

#include "mocomp/sim/target_motion.h"

namespace mocomp::sim {

// A target that follows a recorded 3-D trace (a breathing marker, say): W_T_O0 moved by the
// trace's displacement from its first sample, expressed in W. Natural cubic splines through the
// samples make it twice differentiable, so the simulated IMU sees a continuous acceleration.
// Before the first sample and after the last the target rests.
class TraceMotion : public TargetMotion {
 public:
  // t_s strictly increasing, at least 4 samples; W_displacement_m in W. Throws
  // std::invalid_argument otherwise. start_s shifts the trace's first sample to that time.
  TraceMotion(const Pose& W_T_O0, std::vector<double> t_s,
              std::vector<Eigen::Vector3d> W_displacement_m, double start_s = 0.0);
  Pose W_T_O(double t_s) const override;

 private:
  Pose W_T_O0_;
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> y_, m_;  // samples and second derivatives of the spline
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_TRACE_MOTION_H_
