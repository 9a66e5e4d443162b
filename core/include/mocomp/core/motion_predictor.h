#ifndef MOCOMP_CORE_MOTION_PREDICTOR_H_
#define MOCOMP_CORE_MOTION_PREDICTOR_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "mocomp/core/analog_forecaster.h"

namespace mocomp {

// How a MotionPredictor predicts.
enum class PredictionMethod {
  kHold,              // the last sample
  kConstantVelocity,  // the last two samples, extrapolated
  kNlms,              // normalised LMS on the last `order` steps, per axis
  kRls,               // recursive least squares on the same, with forgetting
  kBlend,             // RLS and hold (or a given alternative), weighted by their recent errors
  kAnalog,            // the method of analogues on the same steps (AnalogForecaster)
  kRlsAnalog,         // the mean of RLS's and the analogues' predictions
};
// "hold", "constant-velocity", "nlms", "rls", "blend", "analog", "rls-analog"; false for another
// name.
bool ParsePredictionMethod(const std::string& name, PredictionMethod* method);
const char* PredictionMethodName(PredictionMethod method);
const char* PredictionMethodNames();  // for error messages

struct MotionPredictorOptions {
  PredictionMethod method = PredictionMethod::kBlend;
  double horizon_s = 0.1;  // how far ahead of the newest sample
  // The linear predictors regress the motion from the newest sample to horizon_s later on the
  // last `order` steps between samples (direct prediction: one model per horizon).
  int order = 12;
  // The steps span this many samples each (p_k - p_{k-stride}, ...): a predictor fed at a
  // tracker's 60 Hz regresses on 10 Hz steps with 6, seeing 1.2 s of the motion with order 12
  // instead of 0.2 s of noise-dominated steps, and learning from every sample. order * stride
  // must stay within kMaxSpan.
  int stride = 1;
  // RLS (and the blend's) regress each axis on the steps of all three axes, not on its own
  // alone: breathing moves the axes together, so the others' steps are more samples of the same
  // motion, each with its own noise (100 ms ahead on the 21 traces: 0.230 mm median RMS
  // against 0.245; 200 ms 0.407 against 0.480). One covariance serves the three axes, whose
  // inputs are the same. nLMS stays per axis.
  bool rls_cross_axis = true;
  double rls_forgetting = 0.999;
  // Bound of the trace of each axis's RLS covariance (1/mm^2): a trace that hardly moves (the
  // recordings' 0.1 mm steps) leaves directions unexcited, whose covariance would grow under
  // forgetting until one sample blows the weights up (30-120 mm errors on 6 of the 21 traces
  // without the bound).
  double rls_max_trace = 10.0;
  double nlms_step = 0.1;
  // kBlend: the weight of RLS follows the errors of about this long (s).
  double blend_time_constant_s = 2.0;
  // kBlend's weight of RLS: false, the ratio of the two candidates' recent squared errors
  // (mse_alt / (mse_rls + mse_alt): cautious, it keeps a share of holding wherever RLS errs,
  // which removed most of RLS's losses to hold on the traces); true, the least-squares weight
  // of target - alt = w (rls - alt), clamped to [0, 1], which a noisy target does not bias,
  // the smaller of its fits over blend_time_constant_s and over a tenth of it. The motion
  // compensator's is true: it learns from the filter's estimate at each frame, whose noise
  // inflates both squared errors alike and pulls their ratio towards 1/2.
  bool blend_least_squares = false;
  // kAnalog and kRlsAnalog: the analogues' neighbours and library (their state is the steps
  // RLS regresses on, of all three axes).
  AnalogForecasterOptions analog;

  static constexpr int kMaxOrder = 24;
  static constexpr int kMaxSpan = 192;  // order * stride
  bool IsValid(std::string* why) const;
};

// Predicts a moving point horizon_s ahead from its samples so far (breathing: a respiratory
// trace, or the EKF's estimate): causal by construction, every prediction is made from the
// samples up to its time. A linear predictor learns online once the truth of a past prediction
// is known (the samples around its time + horizon_s, interpolated). Positions in metres, modelled
// in millimetres inside (the options' constants are in those units). Real-time: no allocation,
// no throw after construction.
class MotionPredictor {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit MotionPredictor(const MotionPredictorOptions& options = {});

  // Takes a sample; false (and ignored) for a non-finite one or one not later than the last.
  // W_alternative_m, when given, is another predictor's position for t_s + horizon_s: kBlend
  // then weighs RLS against it instead of against holding (a motion compensator's own
  // prediction, which it falls back to where the motion is not periodic).
  bool Add(double t_s, const Eigen::Vector3d& W_p_m,
           const Eigen::Vector3d* W_alternative_m = nullptr);
  // The position (m) predicted for the newest sample's time + horizon_s; before the first sample
  // the origin, before order * stride + 1 samples the last one (or the alternative).
  Eigen::Vector3d Predict() const;
  // The learnt predictor's (nLMS, RLS, the analogues or RLS and the analogues) part of it alone;
  // the last sample until it has steps.
  Eigen::Vector3d LinearPrediction() const;
  // Whether the learnt predictor has had the order * stride steps it regresses on.
  bool has_linear() const { return count_ > LinearSpan(); }
  // kBlend: the weight of RLS (0: hold, or the alternative, only).
  double rls_weight() const { return rls_weight_; }
  int64_t samples() const { return count_; }

 private:
  static constexpr int kCapacity = 256;  // samples kept: order * stride + those within the horizon
  static constexpr int kMaxFeatures = 3 * MotionPredictorOptions::kMaxOrder;
  using Weights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFeatures>;
  using Covariance =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxFeatures, kMaxFeatures>;
  struct Sample {
    double t_s = 0.0;
    Eigen::Vector3d p_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d linear_mm = Eigen::Vector3d::Zero();  // what the learnt one predicted here
    Eigen::Vector3d alternative_mm = Eigen::Vector3d::Zero();  // kBlend's other candidate
  };
  int LinearSpan() const { return options_.order * options_.stride; }

  const Sample& At(int64_t k) const { return ring_[static_cast<size_t>(k % kCapacity)]; }
  Sample& At(int64_t k) { return ring_[static_cast<size_t>(k % kCapacity)]; }
  // The steps before sample k on one axis, s the stride: p_k - p_{k-s}, ...,
  // p_{k-(order-1)s} - p_{k-order s}; with cross_axis those of the three axes, lag by lag (the
  // same for every axis).
  Weights Features(int64_t k, int axis, bool cross_axis) const;
  bool CrossAxis() const;                   // RLS with options_.rls_cross_axis
  Eigen::Vector3d Linear(int64_t k) const;  // the learnt predictor's position from sample k
  void Learn(int64_t j, const Eigen::Vector3d& target_mm);

  MotionPredictorOptions options_;
  std::array<Sample, kCapacity> ring_;
  int64_t count_ = 0;
  int64_t next_to_learn_ = 0;
  std::array<Weights, 3> w_;
  std::array<Covariance, 3> P_;  // per axis; across axes P_[0] alone
  std::optional<AnalogForecaster> analog_;  // kAnalog and kRlsAnalog only
  // kBlend's running means (mm^2) over blend_time_constant_s: RLS's and the alternative's
  // squared errors, and the two sums of the least-squares weight; and those two sums over a
  // tenth of the time constant.
  std::array<double, 4> blend_means_{};
  std::array<double, 2> fast_sums_{};
  bool scored_ = false;
  double first_scored_t_s_ = 0.0;
  double rls_weight_ = 0.0;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_MOTION_PREDICTOR_H_
