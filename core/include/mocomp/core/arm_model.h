#ifndef MOCOMP_CORE_ARM_MODEL_H_
#define MOCOMP_CORE_ARM_MODEL_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/frames.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp {

// Mass properties of one link. Link i moves with joint i; its frame L_i is DH frame i-1 turned
// by q_i about z (so L_i's origin is on the joint axis and frame i = L_i * Tz(d) Tx(a) Rx(alpha)).
struct LinkDynamics {
  double mass_kg = 1.0;
  Eigen::Vector3d L_p_com_m = Eigen::Vector3d::Zero();             // centre of mass in L_i
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Constant(0.01);  // principal, axes of L_i
};

// A flexible-joint serial arm: kinematics, mass properties and the series-elastic drives.
struct ArmModel {
  std::vector<DhJoint> dh;
  std::vector<LinkDynamics> links;
  std::vector<double> stiffness_nm_per_rad;        // joint spring K
  std::vector<double> spring_damping_nms_per_rad;  // structural damping of the spring
  std::vector<double> motor_inertia_kgm2;          // rotor inertia, reflected to the link side
  Eigen::Vector3d B_g_mps2{0.0, 0.0, -9.81};       // gravity in the base frame

  int num_joints() const { return static_cast<int>(dh.size()); }
  SerialChain Chain() const { return SerialChain(dh); }
  JointVector Stiffness() const;

  // Throws std::invalid_argument naming the first inconsistent or non-physical entry.
  void Validate() const;

  // The shipped default (DESIGN.md section 6): a 7-DoF arm of the DLR LWR-III / KUKA LWR4+
  // family, standard DH, a = 0, d = [0.3105, 0, 0.400, 0, 0.390, 0, 0.078] m,
  // alpha = [+90, -90, -90, +90, +90, -90, 0] deg, limits +-[170,120,170,120,170,120,170] deg,
  // 10 kg in all (with a 0.4 kg tool and marker body), joint stiffness of order 1e4 N*m/rad.
  static ArmModel MiroLike();
};

// Gravity torques g(q) (N*m) of the link-side dynamics M(q) qdd + C qd + g(q) = tau: the joint
// torques that hold the arm still against gravity. Torques() does not allocate.
class GravityModel {
 public:
  explicit GravityModel(const ArmModel& arm);
  JointVector Torques(const JointVector& q) const;

 private:
  SerialChain chain_;
  std::vector<LinkDynamics> links_;
  Eigen::Vector3d B_g_;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_ARM_MODEL_H_
