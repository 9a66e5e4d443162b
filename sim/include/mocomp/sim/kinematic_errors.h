#ifndef MOCOMP_SIM_KINEMATIC_ERRORS_H_
#define MOCOMP_SIM_KINEMATIC_ERRORS_H_

#include <random>
#include <string>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"

namespace mocomp::sim {

// How far the true (simulated) arm and its registration differ from what the robot knows.
// All 1 sigma. The defaults make the uncorrected robot drift by about 1 mm per 100 mm of
// motion, as in the paper (DESIGN.md section 6).
struct KinematicErrorOptions {
  double dh_length_sigma_m = 0.5e-3;               // a and d of every joint
  double dh_angle_sigma_rad = 0.1 * M_PI / 180.0;  // alpha of every joint
  double joint_offset_sigma_rad = 0.15 * M_PI / 180.0;
  double stiffness_rel_sigma = 0.05;  // relative error of each joint stiffness
  // Residual of the registration (W_T_B, H_T_M) after it was calibrated at the start pose.
  double registration_sigma_m = 0.2e-3;
  double registration_sigma_rad = 0.02 * M_PI / 180.0;

  bool IsValid(std::string* why) const;

  // A task-space config's `kinematic_errors:` section (angles in deg).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("dh_length_sigma_m", &dh_length_sigma_m);
    a->Visit("dh_angle_sigma_deg", &dh_angle_sigma_rad, kDegPerRad);
    a->Visit("joint_offset_sigma_deg", &joint_offset_sigma_rad, kDegPerRad);
    a->Visit("stiffness_rel_sigma", &stiffness_rel_sigma);
    a->Visit("registration_sigma_m", &registration_sigma_m);
    a->Visit("registration_sigma_deg", &registration_sigma_rad, kDegPerRad);
  }
};

// The true arm: the nominal one with random DH, joint-offset and stiffness errors.
ArmModel PerturbArm(const ArmModel& nominal, const KinematicErrorOptions& options,
                    std::mt19937_64* rng);

// A pose moved by a random rigid error with the given translation and rotation sigmas.
Pose PerturbPose(const Pose& T, double sigma_m, double sigma_rad, std::mt19937_64* rng);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_KINEMATIC_ERRORS_H_
