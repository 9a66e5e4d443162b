#include "mocomp/sim/calibration_experiment.h"

#include <algorithm>
#include <random>

#include "mocomp/core/check.h"
#include "mocomp/core/random_vector.h"
#include "mocomp/sim/ots_model.h"

namespace mocomp::sim {

KinematicErrorOptions CalibrationScenario::CalibrationKinematicErrors() {
  KinematicErrorOptions o;
  o.dh_length_sigma_m = 0.5e-3;
  o.dh_angle_sigma_rad = 0.05 * M_PI / 180.0;
  o.joint_offset_sigma_rad = 0.05 * M_PI / 180.0;
  return o;
}

CalibrationData SimulateCalibration(const CalibrationScenario& sc) {
  ThrowUnlessValid(sc.robot, "TaskSpaceScenario");
  MOCOMP_THROW_UNLESS(
      sc.num_samples >= 1 && sc.bumped_samples >= 0 && sc.bumped_samples <= sc.num_samples,
      "CalibrationScenario: 0 <= bumped_samples <= num_samples, num_samples >= 1");
  std::mt19937_64 rng(sc.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CalibrationData d;
  d.true_chain = sc.robot.nominal_arm.dh;
  if (sc.kinematic_error) {
    // Drawn from its own stream, so that the samples are those of the error-free scenario.
    std::mt19937_64 arm_rng(sc.seed ^ 0x9e3779b97f4a7c15ULL);
    d.true_chain = PerturbArm(sc.robot.nominal_arm, sc.kinematic_errors, &arm_rng).dh;
  }
  const SerialChain chain(d.true_chain);
  OtsModel ots(sc.robot.ots, rng());
  d.session.chain = sc.robot.nominal_arm.dh;
  d.session.robot_markers = sc.robot.robot_markers;
  d.session.ots = sc.robot.ots;
  d.W_T_B = sc.robot.W_T_B;
  d.H_T_M = sc.robot.H_T_M;
  const JointVector lo = chain.q_min(), hi = chain.q_max();
  std::vector<MarkerObservation> seen;
  for (int i = 0; i < sc.num_samples; ++i) {
    CalibrationSample s;
    s.q = sc.robot.q_start;
    for (int j = 0; j < s.q.size(); ++j) {
      const bool moves =
          sc.moving_joints.empty() ||
          std::find(sc.moving_joints.begin(), sc.moving_joints.end(), j) != sc.moving_joints.end();
      if (moves) s.q[j] = std::clamp(s.q[j] + sc.joint_spread_rad * u(rng), lo[j], hi[j]);
    }
    ots.Observe(sc.robot.robot_markers, d.W_T_B * chain.ForwardKinematics(s.q) * d.H_T_M, &seen);
    // The bumped samples are spread over the session (3, 3 + n/k, ...).
    const bool bumped = sc.bumped_samples > 0 && i % (sc.num_samples / sc.bumped_samples) == 3 &&
                        static_cast<int>(d.bumped.size()) < sc.bumped_samples;
    if (bumped && !seen.empty()) {
      seen[0].W_p += sc.bump_m * DrawVector<3>(u, rng).normalized();
      d.bumped.push_back(i);
    }
    s.markers = seen;
    d.session.samples.push_back(s);
  }
  return d;
}

Eigen::VectorXd TrueDhCorrections(const CalibrationData& data) {
  const std::vector<DhJoint>& nominal = data.session.chain;
  MOCOMP_THROW_UNLESS(data.true_chain.size() == nominal.size(),
                      "TrueDhCorrections: the true and the nominal chain differ in length");
  Eigen::VectorXd c(4 * nominal.size());
  for (size_t i = 0; i < nominal.size(); ++i) {
    const DhJoint &t = data.true_chain[i], &n = nominal[i];
    c.segment<4>(4 * static_cast<Eigen::Index>(i)) << t.a_m - n.a_m, t.alpha_rad - n.alpha_rad,
        t.d_m - n.d_m, t.theta_offset_rad - n.theta_offset_rad;
  }
  return c;
}

}  // namespace mocomp::sim
