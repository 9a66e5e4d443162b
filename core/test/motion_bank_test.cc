// The EKF's bank of motion priors (OtsImuEkfOptions::motion_bank).

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

constexpr double kImuDt = 1.0 / 500.0, kFrameDt = 1.0 / 60.0, kLatency = 0.03;
const Eigen::Vector3d kG = testing::kTiltedGravity;

// A target at rest that starts a 2 Hz swing of 5 cm at t_start (its acceleration jumps from 0
// to 7.9 m/s^2 and its jerk reaches 99 m/s^3) and comes to rest again after `periods` swings,
// without rotating. Position and velocity are continuous, the acceleration is not: the motion
// changes at once.
struct SwingMotion {
  double t_start = 2.0;
  int periods = 4;
  double amplitude_m = 0.05, omega = 2.0 * M_PI * 2.0;
  Eigen::Vector3d origin{0.1, 0.2, 1.6}, axis = Eigen::Vector3d(1.0, 0.5, -0.3).normalized();

  bool Moving(double t) const { return t >= t_start && t < t_start + periods * 2.0 * M_PI / omega; }
  Pose W_T_O(double t) const {
    Pose T = Pose::Identity();
    const double s = Moving(t) ? amplitude_m * (1.0 - std::cos(omega * (t - t_start))) : 0.0;
    T.translation() = origin + s * axis;
    return T;
  }
  ImuSample Imu(double t) const {
    const double a = Moving(t) ? amplitude_m * omega * omega * std::cos(omega * (t - t_start)) : 0;
    return {t, Eigen::Vector3d::Zero(), a * axis - kG};
  }
};

OtsImuEkfOptions BankOptions(const std::vector<MotionPrior>& bank) {
  OtsImuEkfOptions o;
  o.motion_bank = bank;
  o.target = testing::AnalyticTarget();
  o.W_g = kG;
  o.ots_latency_s = kLatency;
  return o;
}

// Feeds the motion at 500 Hz IMU and 60 Hz frames (0.1 mm marker noise, 0.02 m/s^2 accelerometer
// noise) from 0 to t1, calling step(t) after each IMU sample.
template <class Step>
void Feed(const SwingMotion& m, double t1, OtsImuEkf* ekf, Step step) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const MarkerBody body = testing::AnalyticTarget();
  std::vector<OtsFrame> queue;
  double next_frame = 0.0;
  for (int k = 0; k * kImuDt <= t1; ++k) {
    const double t = k * kImuDt;
    while (next_frame <= t + 1e-12) {
      OtsFrame f;
      f.t_rx_s = next_frame + kLatency;
      for (int j = 0; j < 4; ++j) {
        const Eigen::Vector3d noise(n(rng), n(rng), n(rng));
        f.Add({j, m.W_T_O(next_frame) * body.markers[j] + 1e-4 * noise, 1.0});
      }
      queue.push_back(f);
      next_frame += kFrameDt;
    }
    ImuSample s = m.Imu(t);
    s.U_a += 0.02 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    ekf->AddImu(s);
    while (!queue.empty() && queue.front().t_rx_s <= t + 1e-12) {
      ekf->AddOtsFrame(queue.front());
      queue.erase(queue.begin());
    }
    step(t);
  }
}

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
}

}  // namespace
}  // namespace mocomp
