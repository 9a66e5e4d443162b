#include "mocomp/calib/pose_suggestion.h"

#include <gtest/gtest.h>

#include "mocomp/calib/cross_validation.h"
#include "mocomp/calib/robot_world_hand_eye.h"
#include "mocomp/sim/calibration_experiment.h"

namespace mocomp::calib {
namespace {

double Largest(const Vector6d& a, const Vector6d& b) {
  return std::max(a.head<3>().maxCoeff(), b.head<3>().maxCoeff());
}

// Three samples to start, then 5 more: the ones suggested from a pool of 60, or the next 5 of
// the pool (random configurations of the same distribution). The suggested ones must leave the
// fit with smaller sigmas, and the sigmas predicted before measuring must be those the fit on
// the measured samples reports (first order in the same noise model: within 20 %).
TEST(PoseSuggestion, SuggestedPosesShrinkTheFittedSigmasMoreThanRandomOnesAsPredicted) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    sim::CalibrationScenario sc;
    sc.num_samples = 63;
    sc.bumped_samples = 0;
    sc.seed = seed;
    const CalibrationSession all = sim::SimulateCalibration(sc).session;
    std::vector<int> start{0, 1, 2}, pool;
    for (int i = 3; i < 63; ++i) pool.push_back(i);
    const RobotWorldHandEyeSummary first = SolveRobotWorldHandEye(SamplesAt(all, start));
    std::vector<JointVector> candidates;
    for (int i : pool) candidates.push_back(all.samples[i].q);
    PoseSuggestionOptions o;
    o.count = 5;
    const PoseSuggestionSummary sug =
        SuggestPoses(SamplesAt(all, start), first.W_T_B, first.H_T_M, candidates, o);
    ASSERT_EQ(sug.suggestions.size(), 5u);
    std::vector<int> suggested = start, random = start;
    for (int k = 0; k < 5; ++k) {
      suggested.push_back(pool[sug.suggestions[k].candidate]);
      random.push_back(pool[k]);
      // log det is submodular: a greedy choice never gains more than the one before it.
      if (k > 0) {
        EXPECT_LE(sug.suggestions[k].information_gain_nats,
                  sug.suggestions[k - 1].information_gain_nats + 1e-9);
      }
    }
    // The prediction is in the session's noise: the fits take it as known too (from the data,
    // 32 markers of 8 samples give its scale to about 15 %, which is not what this checks).
    RobotWorldHandEyeOptions known;
    known.scale_from_data = false;
    const RobotWorldHandEyeSummary s = SolveRobotWorldHandEye(SamplesAt(all, suggested), known);
    const RobotWorldHandEyeSummary r = SolveRobotWorldHandEye(SamplesAt(all, random), known);
    const double fitted = Largest(s.sigma_W_T_B, s.sigma_H_T_M);
    const double predicted =
        Largest(sug.suggestions.back().sigma_W_T_B, sug.suggestions.back().sigma_H_T_M);
    EXPECT_LT(fitted, Largest(r.sigma_W_T_B, r.sigma_H_T_M));
    EXPECT_NEAR(predicted, fitted, 0.2 * fitted);
    EXPECT_LT(predicted, Largest(sug.sigma_W_T_B, sug.sigma_H_T_M));
  }
}

TEST(PoseSuggestion, ASessionTurningAboutOneAxisAsksForAnotherAxisFirst) {
  // Only the first joint moves: rotations about one axis leave parts of the registration
  // undetermined. The first suggestion must be the candidate that determines them, gaining far
  // more than any later one.
  sim::CalibrationScenario sc;
  sc.num_samples = 8;
  sc.bumped_samples = 0;
  sc.moving_joints = {0};
  const CalibrationSession one_axis = sim::SimulateCalibration(sc).session;
  const RobotWorldHandEyeSummary fit = SolveRobotWorldHandEye(one_axis);
  sc.moving_joints = {};
  sc.num_samples = 20;
  sc.seed = 7;
  std::vector<JointVector> candidates;
  for (const CalibrationSample& s : sim::SimulateCalibration(sc).session.samples)
    candidates.push_back(s.q);
  const PoseSuggestionSummary sug = SuggestPoses(one_axis, fit.W_T_B, fit.H_T_M, candidates);
  ASSERT_EQ(sug.suggestions.size(), 5u);
  EXPECT_GT(sug.suggestions[0].information_gain_nats,
            5.0 * sug.suggestions[1].information_gain_nats);
}

TEST(PoseSuggestion, RejectsCandidatesOfTheWrongSize) {
  sim::CalibrationScenario sc;
  sc.num_samples = 5;
  const CalibrationSession s = sim::SimulateCalibration(sc).session;
  JointVector q(2);
  q << 0.0, 0.0;
  EXPECT_THROW(SuggestPoses(s, Pose::Identity(), Pose::Identity(), {q}), std::invalid_argument);
  EXPECT_THROW(SuggestPoses(s, Pose::Identity(), Pose::Identity(), {}), std::invalid_argument);
  PoseSuggestionOptions bad;
  bad.count = 0;
  EXPECT_THROW(SuggestPoses(s, Pose::Identity(), Pose::Identity(), {s.samples[0].q}, bad),
               std::invalid_argument);
}

TEST(PoseSuggestion, SampledCandidatesRespectTheLimitsAndTheBox) {
  sim::CalibrationScenario sc;
  sc.num_samples = 3;
  const std::vector<DhJoint> chain = sim::SimulateCalibration(sc).session.chain;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.3, -0.3, 0.2), Eigen::Vector3d(0.3, 0.3, 0.8));
  const SerialChain arm(chain);
  const JointVector wide = JointVector::Constant(arm.num_joints(), 10.0);
  const std::vector<JointVector> c = SampleCandidateConfigurations(chain, -wide, wide, 50, 1, &box);
  ASSERT_EQ(c.size(), 50u);
  for (const JointVector& q : c) {
    EXPECT_TRUE(arm.WithinLimits(q));
    EXPECT_TRUE(box.contains(arm.ForwardKinematics(q).translation()));
  }
}

}  // namespace
}  // namespace mocomp::calib
