#include "mocomp/core/arm_model.h"

#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp {
namespace {
constexpr double kDeg = M_PI / 180.0;

// Inertia of a solid cylinder of radius r and length l, averaged over its axes so that it does
// not depend on which axis the link points along.
Eigen::Vector3d RoundInertia(double m, double r, double l) {
  return Eigen::Vector3d::Constant(m * (3.0 * r * r + l * l) / 12.0 + m * r * r / 6.0);
}
}  // namespace

JointVector ArmModel::Stiffness() const {
  JointVector K(num_joints());
  for (int i = 0; i < num_joints(); ++i) K[i] = stiffness_nm_per_rad[i];
  return K;
}

void ArmModel::Validate() const {
  const size_t n = dh.size();
  MOCOMP_THROW_UNLESS(n >= 1 && static_cast<int>(n) <= kMaxJoints,
                      "arm model: 1 to " << kMaxJoints << " joints expected, got " << n);
  MOCOMP_THROW_UNLESS(links.size() == n,
                      "arm model: " << n << " links expected, got " << links.size());
  MOCOMP_THROW_UNLESS(
      stiffness_nm_per_rad.size() == n && spring_damping_nms_per_rad.size() == n &&
          motor_inertia_kgm2.size() == n,
      "arm model: stiffness, spring_damping and motor_inertia need " << n << " entries");
  for (size_t i = 0; i < n; ++i) {
    MOCOMP_THROW_UNLESS(links[i].mass_kg > 0.0 && (links[i].inertia_kgm2.array() > 0.0).all() &&
                            links[i].L_p_com_m.allFinite(),
                        "arm model: link " << i + 1 << " needs a positive mass and inertia");
    MOCOMP_THROW_UNLESS(stiffness_nm_per_rad[i] > 0.0,
                        "arm model: joint " << i + 1 << " stiffness must be positive");
    MOCOMP_THROW_UNLESS(spring_damping_nms_per_rad[i] >= 0.0,
                        "arm model: joint " << i + 1 << " spring damping must be >= 0");
    MOCOMP_THROW_UNLESS(motor_inertia_kgm2[i] > 0.0,
                        "arm model: joint " << i + 1 << " motor inertia must be positive");
  }
  MOCOMP_THROW_UNLESS(B_g_mps2.allFinite(), "arm model: gravity must be finite");
  SerialChain chain(dh);  // validates the DH table
}

ArmModel ArmModel::MiroLike() {
  ArmModel arm;
  const double d[7] = {0.3105, 0.0, 0.400, 0.0, 0.390, 0.0, 0.078};
  const double alpha[7] = {90, -90, -90, 90, 90, -90, 0};
  const double limit[7] = {170, 120, 170, 120, 170, 120, 170};
  // Masses (kg) and centres of mass in L_i: along the link towards the next joint.
  const double mass[7] = {2.0, 2.0, 1.8, 1.6, 1.2, 0.8, 0.6};
  const Eigen::Vector3d com[7] = {{0, 0, 0.20}, {0, 0.10, 0}, {0, 0, 0.22}, {0, -0.10, 0},
                                  {0, 0, 0.20}, {0, 0.03, 0}, {0, 0, 0.10}};
  const double length[7] = {0.30, 0.20, 0.40, 0.20, 0.39, 0.10, 0.20};
  const double stiffness[7] = {1.5e4, 1.5e4, 1.0e4, 1.0e4, 8.0e3, 5.0e3, 5.0e3};
  const double motor[7] = {0.6, 0.6, 0.3, 0.3, 0.15, 0.10, 0.10};
  for (int i = 0; i < 7; ++i) {
    DhJoint j;
    j.d_m = d[i];
    j.alpha_rad = alpha[i] * kDeg;
    j.q_min_rad = -limit[i] * kDeg;
    j.q_max_rad = limit[i] * kDeg;
    arm.dh.push_back(j);
    LinkDynamics l;
    l.mass_kg = mass[i];
    l.L_p_com_m = com[i];
    l.inertia_kgm2 = RoundInertia(mass[i], 0.06, length[i]);
    arm.links.push_back(l);
    arm.stiffness_nm_per_rad.push_back(stiffness[i]);
    arm.spring_damping_nms_per_rad.push_back(5.0);
    arm.motor_inertia_kgm2.push_back(motor[i]);
  }
  return arm;
}

GravityModel::GravityModel(const ArmModel& arm)
    : chain_(arm.dh), links_(arm.links), B_g_(arm.B_g_mps2) {}

JointVector GravityModel::Torques(const JointVector& q) const {
  const int n = chain_.num_joints();
  SerialChain::Frames F;
  chain_.AllFrames(q, &F);
  // Centres of mass in Bk: L_i = F[i-1] * Rz(q_i).
  Eigen::Vector3d p_com[kMaxJoints];
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d Rz =
        Eigen::AngleAxisd(q[i] + chain_.joints()[i].theta_offset_rad, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    p_com[i] = F[i].translation() + F[i].linear() * Rz * links_[i].L_p_com_m;
  }
  JointVector g = JointVector::Zero(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d z = F[j].linear().col(2);
    const Eigen::Vector3d o = F[j].translation();
    for (int i = j; i < n; ++i) {
      // tau_j = -J_com_i,j^T m_i g: the torque that balances gravity.
      g[j] -= z.cross(p_com[i] - o).dot(links_[i].mass_kg * B_g_);
    }
  }
  return g;
}

}  // namespace mocomp
