#ifndef MOCOMP_SIM_JOINT_CONTROLLER_H_
#define MOCOMP_SIM_JOINT_CONTROLLER_H_

#include <string>
#include <vector>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/frames.h"

namespace mocomp::sim {

// Gains of the robot's own joint controller, per joint. Defaults are derived from a closed-loop
// bandwidth and damping by JointControllerGains::Tuned.
struct JointControllerGains {
  std::vector<double> kp;  // motor position (N*m/rad)
  std::vector<double> kd;  // motor velocity (N*m*s/rad)
  std::vector<double> kt;  // joint torque (dimensionless): scales the motor inertia down by 1+kt
  std::vector<double> ks;  // joint torque rate (s)
  std::vector<double> ki;  // integral of the link-side position error (N*m/(rad*s))
  double integral_limit_nm = 5.0;  // clamp of each integral torque (anti wind-up)
  // Low-pass of the commanded acceleration (the feed-forward): a tenth of the robot rate takes
  // out cycle-to-cycle noise and delays it by 0.5 ms.
  double accel_filter_hz = 300.0;

  bool IsValid(int num_joints, std::string* why) const;

  // Gains that place the rigid mode of each joint at bandwidth_hz with damping ratio zeta,
  // for an inertia seen at that joint of motor inertia + a typical link inertia.
  static JointControllerGains Tuned(const ArmModel& arm, double bandwidth_hz = 8.0,
                                    double zeta = 0.9, double torque_gain = 1.0,
                                    double integral_hz = 0.5);
};

// The robot's own joint controller at the robot rate (the MIRO's full-state feedback, paper
// III.C and [10]): state feedback on motor position and velocity, joint torque and its rate,
// an integral of the link-side position error, and gravity compensation from the model:
//   tau_d   = g(q_d) + I_link qdd_d
//   theta_d = q_d + K^-1 tau_d
//   u = tau_d + B qdd_d + kp (theta_d - theta) + kd (qd_d - thetad) + kt (tau_d - tau) - ks taud
//       + ki * integral(q_d - q_hat),   q_hat = theta - K^-1 tau (eq. 8).
// Update() does not allocate or throw.
class JointController {
 public:
  // model: what the controller believes about the arm (the nominal model).
  JointController(const ArmModel& model, const JointControllerGains& gains, double dt_s);

  // Motor torque for the desired link-side position q_d and velocity qd_d.
  JointVector Update(const JointVector& q_d, const JointVector& qd_d, const JointVector& theta,
                     const JointVector& theta_dot, const JointVector& tau);

  void Reset();

 private:
  ArmModel model_;
  GravityModel gravity_;
  JointControllerGains gains_;
  double dt_s_;
  JointVector K_, kp_, kd_, kt_, ks_, ki_;
  JointVector integral_;
  JointVector link_inertia_, motor_inertia_;  // per joint, for the acceleration feed-forward
  JointVector last_tau_, last_qd_d_, qdd_d_;
  double accel_alpha_ = 1.0;
  bool has_last_tau_ = false;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_JOINT_CONTROLLER_H_
