#include "mocomp/sim/kinematic_errors.h"

#include "mocomp/core/se3.h"

namespace mocomp::sim {

bool KinematicErrorOptions::IsValid(std::string* why) const {
  const bool ok = dh_length_sigma_m >= 0.0 && dh_angle_sigma_rad >= 0.0 &&
                  joint_offset_sigma_rad >= 0.0 && stiffness_rel_sigma >= 0.0 &&
                  stiffness_rel_sigma < 0.5 && registration_sigma_m >= 0.0 &&
                  registration_sigma_rad >= 0.0;
  if (!ok && why) *why = "sigmas must be >= 0 (stiffness_rel_sigma below 0.5)";
  return ok;
}

ArmModel PerturbArm(const ArmModel& nominal, const KinematicErrorOptions& o,
                    std::mt19937_64* rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  ArmModel arm = nominal;
  for (int i = 0; i < arm.num_joints(); ++i) {
    DhJoint& j = arm.dh[i];
    j.a_m += o.dh_length_sigma_m * n01(*rng);
    j.d_m += o.dh_length_sigma_m * n01(*rng);
    j.alpha_rad += o.dh_angle_sigma_rad * n01(*rng);
    j.theta_offset_rad += o.joint_offset_sigma_rad * n01(*rng);
    arm.stiffness_nm_per_rad[i] *= 1.0 + o.stiffness_rel_sigma * n01(*rng);
  }
  return arm;
}

Pose PerturbPose(const Pose& T, double sigma_m, double sigma_rad, std::mt19937_64* rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  Vector6d xi;
  for (int k = 0; k < 3; ++k) xi[k] = sigma_m * n01(*rng);
  for (int k = 3; k < 6; ++k) xi[k] = sigma_rad * n01(*rng);
  return T * ExpSe3(xi);
}

}  // namespace mocomp::sim
