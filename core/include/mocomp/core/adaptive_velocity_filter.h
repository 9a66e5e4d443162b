#ifndef MOCOMP_CORE_ADAPTIVE_VELOCITY_FILTER_H_
#define MOCOMP_CORE_ADAPTIVE_VELOCITY_FILTER_H_

#include <array>
#include <string>

#include <Eigen/Core>

namespace mocomp {

struct AdaptiveVelocityFilterOptions {
  // Bandwidths of the observer bank (Hz), increasing. Slow motion (breathing) is served best by
  // the slow ones; fast hand-held motion by the measured velocity itself.
  static constexpr int kNumObservers = 6;
  std::array<double, kNumObservers> bandwidths_hz = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
  // Each candidate is scored by how well it predicts the measured position this far ahead (s),
  // the order of the delays the compensator predicts across; a prediction is made every
  // score_period_s.
  double score_horizon_s = 0.03;
  double score_period_s = 0.01;
  // The scores are running means of the squared prediction errors that rise with
  // score_rise_time_constant_s and fall with score_fall_time_constant_s: a candidate that
  // starts to lag (the target starts to move) loses its weight within tens of milliseconds,
  // one that becomes good gains it slowly.
  double score_rise_time_constant_s = 0.01;
  double score_fall_time_constant_s = 0.5;
  // Time constant of the blend of the velocities towards the best scored candidate (s).
  double blend_time_constant_s = 0.02;

  bool IsValid(std::string* why) const;
};

// The velocity of a moving point for predicting it across short delays, from its noisy but
// undelayed position and velocity (the EKF's latency-compensated estimate of the target).
//
// With the design's 2 mg/sqrt(Hz) accelerometer the EKF's velocity is off by about 9 mm/s RMS,
// which a 40 ms prediction turns into 0.35 mm, while a breathing chest moves at only 4-8 mm/s
// RMS. A slower velocity estimate helps slow motion and hurts fast motion, so the bandwidth has
// to follow the motion. The candidates are a bank of third-order tracking observers on the
// position, each with the characteristic polynomial (s + w)^3 (no lag for a constant
// acceleration),
//   e = p_m - p,   p' = v + 3 w e,   v' = a + 3 w^2 e,   a' = w^3 e,
// and the measured velocity itself. Every score period each candidate predicts the measured
// position T ahead, p_m + v T + a_f T^2 / 2 (all with the same p_m and the fastest observer's
// acceleration a_f, so that only the velocities differ); when the time comes the squared error
// against the measured position updates its score. The output velocity blends towards the
// candidate with the smallest score. Real-time: no allocation, no throw.
class AdaptiveVelocityFilter {
 public:
  static constexpr int kNumCandidates = AdaptiveVelocityFilterOptions::kNumObservers + 1;

  // Throws std::invalid_argument for invalid options.
  explicit AdaptiveVelocityFilter(const AdaptiveVelocityFilterOptions& options = {});

  // Restarts every observer at W_p_m (m) moving with W_v_mps, forgets the scores and starts on
  // the measured velocity.
  void Reset(const Eigen::Vector3d& W_p_m, const Eigen::Vector3d& W_v_mps);

  // One step of dt_s with the measured position (m) and velocity (m/s). Returns the velocity
  // to predict with. A non-finite input or dt_s <= 0 is skipped; after a gap of more than
  // 0.5 s the filter restarts on the measured velocity.
  const Eigen::Vector3d& Step(double dt_s, const Eigen::Vector3d& W_p_m,
                              const Eigen::Vector3d& W_v_mps);

  const Eigen::Vector3d& velocity() const { return v_; }
  // The velocity of observer i (m/s), slowest first.
  const Eigen::Vector3d& observer_velocity(int i) const { return observers_[i].v; }
  // The blend weights (sum 1) and the scores (m^2), per candidate: candidate i < kNumObservers
  // is observer i, the last is the measured velocity.
  const std::array<double, kNumCandidates>& weights() const { return weight_; }
  const std::array<double, kNumCandidates>& scores() const { return score_; }

 private:
  static constexpr int kN = AdaptiveVelocityFilterOptions::kNumObservers;
  static constexpr int kC = kNumCandidates;
  // Predictions waiting for their time: a horizon of up to kMaxPending - 1 score periods.
  static constexpr int kMaxPending = 128;
  static constexpr double kMaxGap_s = 0.5;
  struct Observer {
    Eigen::Vector3d p, v, a;
  };
  struct Pending {
    double due_s;
    std::array<Eigen::Vector3d, kC> W_p;
  };

  void ScoreDuePredictions(const Eigen::Vector3d& W_p_m);
  void Predict(const Eigen::Vector3d& W_p_m, const Eigen::Vector3d& W_v_m);

  AdaptiveVelocityFilterOptions options_;
  std::array<double, kN> w_radps_{};            // the observers' natural frequencies
  double score_rise_ = 0.0, score_fall_ = 0.0;  // running-mean gains per score period
  std::array<Observer, kN> observers_;
  std::array<double, kC> score_{}, weight_{};
  std::array<Pending, kMaxPending> pending_;
  int pending_begin_ = 0, pending_size_ = 0;
  double t_s_ = 0.0, next_prediction_s_ = 0.0;
  bool scored_ = false;
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_ADAPTIVE_VELOCITY_FILTER_H_
