#ifndef MOCOMP_SIM_SEA_ARM_H_
#define MOCOMP_SIM_SEA_ARM_H_

#include <memory>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/frames.h"

namespace mocomp::sim {

// A flexible-joint arm simulated with Bullet's btMultiBody (Featherstone, double precision).
// The links are Bullet's; each joint is driven through a spring K and damper D by a motor of
// inertia B that this class integrates:
//   B thetadd = u - tau,   tau = K (theta - q) + D (thetad - qd),
// and tau, applied to the link joint, is what the joint torque sensor reads. The base frame of
// the simulation is the arm's true base, with gravity B_g.
class SeaArm {
 public:
  // The arm starts at rest at link-side q0 with its motors wound up against gravity.
  // dt_s is one control cycle; each is integrated in `substeps` Bullet steps.
  // Throws std::invalid_argument for an invalid model or q0 of the wrong size.
  SeaArm(const ArmModel& model, const JointVector& q0, double dt_s, int substeps = 2);
  ~SeaArm();
  SeaArm(const SeaArm&) = delete;
  SeaArm& operator=(const SeaArm&) = delete;

  // One control cycle with motor torques u (N*m, link side).
  void Step(const JointVector& u);

  const JointVector& q() const { return q_; }           // link position (rad)
  const JointVector& qdot() const { return qdot_; }     // link velocity (rad/s)
  const JointVector& theta() const { return theta_; }   // motor position (rad)
  const JointVector& theta_dot() const { return theta_dot_; }
  const JointVector& tau() const { return tau_; }       // joint torque sensor (N*m)
  double time_s() const { return time_s_; }

  // The hand pose in the true base as Bullet's links place it (for cross-checks).
  Pose BulletHandPose() const;

 private:
  struct Bullet;
  ArmModel model_;
  std::unique_ptr<Bullet> bullet_;
  double dt_s_;
  int substeps_;
  double time_s_ = 0.0;
  JointVector q_, qdot_, theta_, theta_dot_, tau_;
  JointVector K_, D_, B_;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_SEA_ARM_H_
