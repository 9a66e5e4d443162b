#include "mocomp/sim/joint_controller.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/se3_lowpass.h"

namespace mocomp::sim {
namespace {

JointVector ToVector(const std::vector<double>& v) {
  JointVector out(static_cast<int>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) out[static_cast<int>(i)] = v[i];
  return out;
}

// A typical link-side inertia per joint: the mass beyond the joint at half its reach.
double TypicalLinkInertia(const ArmModel& arm, int joint) {
  double reach = 0.0, mass = 0.0;
  for (int i = joint; i < arm.num_joints(); ++i) {
    reach += std::abs(arm.dh[i].d_m) + std::abs(arm.dh[i].a_m);
    mass += arm.links[i].mass_kg;
  }
  return mass * 0.25 * reach * reach + arm.links[joint].inertia_kgm2.maxCoeff();
}

}  // namespace

bool JointControllerGains::IsValid(int n, std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  const size_t N = static_cast<size_t>(n);
  if (kp.size() != N || kd.size() != N || kt.size() != N || ks.size() != N || ki.size() != N) {
    return fail("kp, kd, kt, ks and ki need " + std::to_string(n) + " entries each");
  }
  for (size_t i = 0; i < N; ++i) {
    if (!(kp[i] > 0.0 && kd[i] >= 0.0 && kt[i] >= 0.0 && ks[i] >= 0.0 && ki[i] >= 0.0)) {
      return fail("joint " + std::to_string(i + 1) + ": kp > 0 and kd, kt, ks, ki >= 0 required");
    }
  }
  if (!(integral_limit_nm >= 0.0)) return fail("integral_limit_nm must be >= 0");
  if (!(accel_filter_hz > 0.0)) return fail("accel_filter_hz must be positive");
  return true;
}

JointControllerGains JointControllerGains::Tuned(const ArmModel& arm, double bandwidth_hz,
                                                 double zeta, double torque_gain,
                                                 double integral_hz) {
  JointControllerGains g;
  const double w = 2.0 * M_PI * bandwidth_hz;
  for (int i = 0; i < arm.num_joints(); ++i) {
    // With torque feedback the motor loop sees (B + I_link) / (1 + kt) in the rigid mode.
    const double inertia = arm.motor_inertia_kgm2[i] + TypicalLinkInertia(arm, i);
    const double scale = 1.0 + torque_gain;
    g.kp.push_back(scale * inertia * w * w);
    g.kd.push_back(scale * 2.0 * zeta * inertia * w);
    g.kt.push_back(torque_gain);
    g.ks.push_back(0.002);
    g.ki.push_back(g.kp.back() * 2.0 * M_PI * integral_hz);
  }
  return g;
}

JointController::JointController(const ArmModel& model, const JointControllerGains& gains,
                                 double dt_s)
    : model_(model), gravity_(model), gains_(gains), dt_s_(dt_s) {
  model_.Validate();
  std::string why;
  MOCOMP_THROW_UNLESS(gains_.IsValid(model_.num_joints(), &why), "JointControllerGains: " << why);
  MOCOMP_THROW_UNLESS(dt_s > 0.0, "JointController: dt_s must be positive");
  K_ = model_.Stiffness();
  kp_ = ToVector(gains_.kp);
  kd_ = ToVector(gains_.kd);
  kt_ = ToVector(gains_.kt);
  ks_ = ToVector(gains_.ks);
  ki_ = ToVector(gains_.ki);
  accel_alpha_ = LowPassAlpha(gains_.accel_filter_hz, dt_s_);
  link_inertia_.resize(model_.num_joints());
  motor_inertia_.resize(model_.num_joints());
  for (int i = 0; i < model_.num_joints(); ++i) {
    link_inertia_[i] = TypicalLinkInertia(model_, i);
    motor_inertia_[i] = model_.motor_inertia_kgm2[i];
  }
  Reset();
}

void JointController::Reset() {
  integral_ = JointVector::Zero(model_.num_joints());
  has_last_tau_ = false;
  qdd_d_ = JointVector::Zero(model_.num_joints());
}

JointVector JointController::Update(const JointVector& q_d, const JointVector& qd_d,
                                    const JointVector& theta, const JointVector& theta_dot,
                                    const JointVector& tau) {
  // Acceleration feed-forward from the commanded velocity: the link inertia through the joint
  // torque, the motor inertia directly. Without it every acceleration of the command shows up
  // as a tracking error of (B + I) a / kp.
  // The command's acceleration is low-passed against cycle-to-cycle noise. It stays quiet
  // because the observer's two-pole correction has no velocity steps at the OTS frames: with
  // the paper's single pole the filter had to be at 5 Hz, which delayed the feed-forward.
  if (has_last_tau_) qdd_d_ += accel_alpha_ * ((qd_d - last_qd_d_) / dt_s_ - qdd_d_);
  last_qd_d_ = qd_d;
  const JointVector& qdd_d = qdd_d_;
  const JointVector tau_d = gravity_.Torques(q_d) + link_inertia_.cwiseProduct(qdd_d);
  const JointVector theta_d = q_d + tau_d.cwiseQuotient(K_);
  const JointVector q_hat = theta - tau.cwiseQuotient(K_);
  const JointVector tau_dot =
      has_last_tau_ ? JointVector((tau - last_tau_) / dt_s_) : JointVector::Zero(tau.size());
  last_tau_ = tau;
  has_last_tau_ = true;
  const double lim = gains_.integral_limit_nm;
  for (int i = 0; i < integral_.size(); ++i) {
    integral_[i] = std::clamp(integral_[i] + ki_[i] * (q_d[i] - q_hat[i]) * dt_s_, -lim, lim);
  }
  return tau_d + motor_inertia_.cwiseProduct(qdd_d) + kp_.cwiseProduct(theta_d - theta) + kd_.cwiseProduct(qd_d - theta_dot) +
         kt_.cwiseProduct(tau_d - tau) - ks_.cwiseProduct(tau_dot) + integral_;
}

}  // namespace mocomp::sim
