// The EKF's bank of motion priors (OtsImuEkfOptions::motion_bank).

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp_testing.h"
#include "swing_motion.h"

namespace mocomp {
namespace {

using testing::BankOptions;
using testing::Feed;
using testing::SwingMotion;

TEST(MotionPrior, NamesRoundTripAndBadNamesAreRefused) {
  for (const char* name : {"imu-input", "acceleration-state:30", "jerk-state:3000"}) {
    MotionPrior p;
    ASSERT_TRUE(ParseMotionPrior(name, &p)) << name;
    EXPECT_EQ(MotionPriorName(p), name);
  }
  MotionPrior p;
  for (const char* bad : {"", "jerk-state", "jerk-state:", "jerk-state:0", "jerk-state:-1",
                          "jerk-state:3x", "imu-input:3", "snap-state:3", "jerk-state:nan"}) {
    EXPECT_FALSE(ParseMotionPrior(bad, &p)) << bad;
  }
}

TEST(MotionPrior, ABankIsParsedWholeOrNotAtAllAndTheBadNameIsGiven) {
  std::vector<MotionPrior> bank;
  std::string bad;
  ASSERT_TRUE(ParseMotionBank({"imu-input", "jerk-state:3"}, &bank, &bad));
  ASSERT_EQ(bank.size(), 2u);
  EXPECT_EQ(bank[1].model, AccelerationModel::kStateWithSnapPrior);
  EXPECT_EQ(bank[1].density, 3.0);
  EXPECT_FALSE(ParseMotionBank({"imu-input", "jerk-state:0", "jerk-state:1"}, &bank, &bad));
  EXPECT_EQ(bad, "jerk-state:0");
  EXPECT_EQ(bank.size(), 2u);  // unchanged
}

TEST(MotionBank, OfOnePriorIsThatPriorsFilter) {
  const SwingMotion m;
  MotionPrior prior{AccelerationModel::kStateWithJerkPrior, 5.0};
  OtsImuEkfOptions single = BankOptions({});
  single.acceleration_model = prior.model;
  single.jerk_density = prior.density;
  OtsImuEkf bank(BankOptions({prior})), one(single);
  std::vector<Pose> poses;
  Feed(m, 3.0, &one, [&](double) { poses.push_back(one.W_T_O()); });
  size_t i = 0;
  double max_difference = 0.0;
  Feed(m, 3.0, &bank, [&](double) {
    if (one.initialised()) {
      max_difference = std::max(max_difference,
                                (bank.W_T_O().matrix() - poses[i].matrix()).cwiseAbs().maxCoeff());
    }
    ++i;
  });
  EXPECT_LT(max_difference, 1e-12);
  EXPECT_EQ(bank.counters().frames_fused, one.counters().frames_fused);
  EXPECT_EQ(bank.counters().imu_samples, one.counters().imu_samples);
  ASSERT_EQ(bank.bank_weights().size(), 1u);
  EXPECT_DOUBLE_EQ(bank.bank_weights()[0], 1.0);
}

TEST(MotionBank, MovesToTheLoosePriorWithinAFifthOfASecondOfAMotionChangeAndBackAtRest) {
  const SwingMotion m;
  const double t_stop = m.t_start + m.periods * 2.0 * M_PI / m.omega;  // 4 s
  OtsImuEkf ekf(BankOptions({{AccelerationModel::kStateWithJerkPrior, 0.5},
                             {AccelerationModel::kStateWithJerkPrior, 50.0}}));
  double stiff_before = 0.0, loose_after_start = 0.0, stiff_after_stop = 0.0;
  double max_error_m = 0.0;
  Feed(m, t_stop + 1.5, &ekf, [&](double t) {
    if (!ekf.initialised()) return;
    const std::vector<double>& w = ekf.bank_weights();
    // The weights are the frames' (the newest fused one is 30 ms older than t).
    if (std::abs(t - (m.t_start - 0.01)) < 1e-9) stiff_before = w[0];
    if (std::abs(t - (m.t_start + 0.2)) < 1e-9) loose_after_start = w[1];
    if (std::abs(t - (t_stop + 1.0)) < 1e-9) stiff_after_stop = w[0];
    if (t > 1.0) {
      max_error_m =
          std::max(max_error_m, (ekf.W_T_O().translation() - m.W_T_O(t).translation()).norm());
    }
  });
  EXPECT_GT(stiff_before, 0.9);
  EXPECT_GT(loose_after_start, 0.9);
  EXPECT_GT(stiff_after_stop, 0.9);
  // The stiff prior alone lags the swing by millimetres (below), the bank does not.
  OtsImuEkfOptions stiff = BankOptions({});
  stiff.acceleration_model = AccelerationModel::kStateWithJerkPrior;
  stiff.jerk_density = 0.5;
  OtsImuEkf alone(stiff);
  double max_error_alone_m = 0.0;
  Feed(m, t_stop + 1.5, &alone, [&](double t) {
    if (alone.initialised() && t > 1.0) {
      max_error_alone_m = std::max(max_error_alone_m,
                                   (alone.W_T_O().translation() - m.W_T_O(t).translation()).norm());
    }
  });
  EXPECT_LT(max_error_m, 0.5 * max_error_alone_m);
}

// A stiff prior holds most of the weight at rest (0.77 here); a gap in the frames as the swing
// starts leaves it coasting on a motion it does not allow. The bank then outputs its first prior
// (the paper's model, which follows the IMU) alone, and is that filter exactly while no frame
// comes.
TEST(MotionBank, CoastsOnItsFirstPriorThroughAGapInTheFrames) {
  const SwingMotion m;
  const double gap_start = m.t_start - 0.1, gap_end = m.t_start + 0.4;
  const std::vector<MotionPrior> priors = {{AccelerationModel::kImuInput, 0.0},
                                           {AccelerationModel::kStateWithJerkPrior, 0.5}};
  OtsImuEkf first(BankOptions({})), coasting(BankOptions(priors));
  OtsImuEkfOptions o = BankOptions(priors);
  o.bank_coast_after_s = 0.0;
  OtsImuEkf mixing(o);
  std::vector<Pose> first_poses;
  Feed(m, gap_end, &first, [&](double) { first_poses.push_back(first.W_T_O()); }, 7, gap_start,
       gap_end);
  // The last frame is captured before gap_start, so the bank coasts from gap_start + 0.1 s on
  // at the latest.
  const double coast_from = gap_start + 0.1 + 1e-6;
  size_t i = 0;
  double max_difference_m = 0.0, coasting_error_m = 0.0, stiff_weight_at_gap = 0.0;
  Feed(
      m, gap_end, &coasting,
      [&](double t) {
        if (std::abs(t - gap_start) < 1e-9) stiff_weight_at_gap = coasting.bank_weights()[1];
        if (t > coast_from) {
          max_difference_m = std::max(
              max_difference_m, (coasting.W_T_O().matrix() - first_poses[i].matrix()).norm());
          coasting_error_m = std::max(
              coasting_error_m, (coasting.W_T_O().translation() - m.W_T_O(t).translation()).norm());
        }
        ++i;
      },
      7, gap_start, gap_end);
  double mixing_error_m = 0.0;
  Feed(
      m, gap_end, &mixing,
      [&](double t) {
        if (t > coast_from) {
          mixing_error_m = std::max(
              mixing_error_m, (mixing.W_T_O().translation() - m.W_T_O(t).translation()).norm());
        }
      },
      7, gap_start, gap_end);
  EXPECT_GT(stiff_weight_at_gap, 0.5);
  EXPECT_LT(max_difference_m, 1e-12);
  // 2.4 against 9.1 mm over the gap.
  EXPECT_LT(coasting_error_m, 0.5 * mixing_error_m);
}

TEST(MotionBank, InvalidBanksAreRefused) {
  OtsImuEkfOptions o = BankOptions(std::vector<MotionPrior>(9));
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("at most 8"), std::string::npos) << why;
  o = BankOptions({{AccelerationModel::kStateWithSnapPrior, 0.0}});
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("densities"), std::string::npos) << why;
  o = BankOptions({});
  o.bank_switch_probability = 1.0;
  EXPECT_FALSE(o.IsValid(&why));
  o = BankOptions({});
  o.bank_coast_after_s = -0.1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("bank_coast_after_s"), std::string::npos) << why;
}

}  // namespace
}  // namespace mocomp
