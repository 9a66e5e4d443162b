#include "mocomp/sim/sea_arm.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include "mocomp/core/check.h"
#include "mocomp/core/serial_chain.h"

static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be built in double precision");

namespace mocomp::sim {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btQuaternion ToBt(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

}  // namespace

struct SeaArm::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btMultiBody> body;
  // Hand frame H in the COM frame of the last link.
  Pose Llast_T_H = Pose::Identity();
  Eigen::Vector3d last_com = Eigen::Vector3d::Zero();

  ~Bullet() {
    if (body) world.removeMultiBody(body.get());
  }
};

SeaArm::SeaArm(const ArmModel& model, const JointVector& q0, double dt_s, int substeps)
    : model_(model), bullet_(std::make_unique<Bullet>()), dt_s_(dt_s), substeps_(substeps) {
  model_.Validate();
  const int n = model_.num_joints();
  MOCOMP_THROW_UNLESS(q0.size() == n, "SeaArm: q0 needs " << n << " entries");
  MOCOMP_THROW_UNLESS(dt_s > 0.0 && substeps >= 1, "SeaArm: dt_s > 0 and substeps >= 1 required");

  // Link i's Bullet frame sits at its centre of mass with the axes of L_i (see arm_model.h).
  // At q = 0, L_i = L_{i-1} * A_{i-1}, A = DH transform at q = 0; the pivot of joint i is the
  // origin of A_{i-1} in L_{i-1}.
  auto body = std::make_unique<btMultiBody>(n, 0.0, btVector3(0, 0, 0), true, false);
  for (int i = 0; i < n; ++i) {
    const LinkDynamics& l = model_.links[i];
    Pose parent_T_this = Pose::Identity();  // L_{i-1} -> L_i at q = 0
    Eigen::Vector3d parent_com = Eigen::Vector3d::Zero();
    if (i > 0) {
      DhJoint prev = model_.dh[i - 1];
      parent_T_this = DhTransform(prev, -prev.theta_offset_rad);
      parent_com = model_.links[i - 1].L_p_com_m;
    }
    // The offset of joint i rotates L_i about its own z at q = 0.
    const Eigen::Matrix3d R_off =
        Eigen::AngleAxisd(model_.dh[i].theta_offset_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d parent_R_this = parent_T_this.linear() * R_off;
    body->setupRevolute(i, l.mass_kg, ToBt(l.inertia_kgm2), i - 1,
                        ToBt(Eigen::Matrix3d(parent_R_this.transpose())), btVector3(0, 0, 1),
                        ToBt(Eigen::Vector3d(parent_T_this.translation() - parent_com)),
                        ToBt(l.L_p_com_m), true);
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setUseGyroTerm(true);
  body->setCanSleep(false);
  body->setHasSelfCollision(false);
  body->setMaxCoordinateVelocity(1e3);
  for (int i = 0; i < n; ++i) body->setJointPos(i, q0[i]);
  bullet_->world.setGravity(ToBt(model_.B_g_mps2));
  bullet_->world.addMultiBody(body.get());
  bullet_->body = std::move(body);
  {
    const DhJoint& last = model_.dh[n - 1];
    // H = L_n * Rz(offset) * Tz(d) Tx(a) Rx(alpha) with the offset already in L_n's axes.
    Pose L_T_H = DhTransform(last, -last.theta_offset_rad);
    L_T_H.translation() -= model_.links[n - 1].L_p_com_m;
    bullet_->Llast_T_H = L_T_H;
  }

  K_ = model_.Stiffness();
  D_.resize(n);
  B_.resize(n);
  for (int i = 0; i < n; ++i) {
    D_[i] = model_.spring_damping_nms_per_rad[i];
    B_[i] = model_.motor_inertia_kgm2[i];
  }
  q_ = q0;
  qdot_ = JointVector::Zero(n);
  tau_ = GravityModel(model_).Torques(q0);
  theta_ = q0 + tau_.cwiseQuotient(K_);
  theta_dot_ = JointVector::Zero(n);
}

SeaArm::~SeaArm() = default;

void SeaArm::Step(const JointVector& u) {
  const int n = model_.num_joints();
  btMultiBody* body = bullet_->body.get();
  const double h = dt_s_ / substeps_;
  for (int s = 0; s < substeps_; ++s) {
    tau_ = K_.cwiseProduct(theta_ - q_) + D_.cwiseProduct(theta_dot_ - qdot_);
    for (int i = 0; i < n; ++i) body->addJointTorque(i, tau_[i]);
    // Semi-implicit Euler for the motors, Featherstone for the links.
    theta_dot_ += (u - tau_).cwiseQuotient(B_) * h;
    theta_ += theta_dot_ * h;
    bullet_->world.stepSimulation(h, 0, h);
    for (int i = 0; i < n; ++i) {
      q_[i] = body->getJointPos(i);
      qdot_[i] = body->getJointVel(i);
    }
  }
  tau_ = K_.cwiseProduct(theta_ - q_) + D_.cwiseProduct(theta_dot_ - qdot_);
  time_s_ += dt_s_;
}

Pose SeaArm::BulletHandPose() const {
  const btMultiBody* body = bullet_->body.get();
  const int last = model_.num_joints() - 1;
  const Pose& L_T_H = bullet_->Llast_T_H;
  Pose B_T_H = Pose::Identity();
  const btVector3 p = body->localPosToWorld(last, ToBt(Eigen::Vector3d(L_T_H.translation())));
  B_T_H.translation() << p.x(), p.y(), p.z();
  btMatrix3x3 local;
  for (int r = 0; r < 3; ++r) {
    local[r] = btVector3(L_T_H.linear()(r, 0), L_T_H.linear()(r, 1), L_T_H.linear()(r, 2));
  }
  const btMatrix3x3 world = body->localFrameToWorld(last, local);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) B_T_H.linear()(r, c) = world[r][c];
  }
  return B_T_H;
}

}  // namespace mocomp::sim
