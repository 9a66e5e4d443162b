#include "mocomp/core/motion_predictor.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp {
namespace {

constexpr double kMm = 1e3;
constexpr struct {
  const char* name;
  PredictionMethod method;
} kMethods[] = {{"hold", PredictionMethod::kHold},
                {"constant-velocity", PredictionMethod::kConstantVelocity},
                {"nlms", PredictionMethod::kNlms},
                {"rls", PredictionMethod::kRls},
                {"blend", PredictionMethod::kBlend},
                {"analog", PredictionMethod::kAnalog},
                {"rls-analog", PredictionMethod::kRlsAnalog}};

bool UsesAnalogues(PredictionMethod m) {
  return m == PredictionMethod::kAnalog || m == PredictionMethod::kRlsAnalog;
}

}  // namespace

bool ParsePredictionMethod(const std::string& name, PredictionMethod* method) {
  for (const auto& m : kMethods) {
    if (name == m.name) {
      *method = m.method;
      return true;
    }
  }
  return false;
}

const char* PredictionMethodName(PredictionMethod method) {
  for (const auto& m : kMethods) {
    if (m.method == method) return m.name;
  }
  return "?";
}

const char* PredictionMethodNames() {
  return "hold, constant-velocity, nlms, rls, blend, analog or rls-analog";
}

bool MotionPredictorOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(horizon_s >= 0.0 && horizon_s < 10.0)) return fail("horizon_s must be in [0, 10) s");
  if (order < 1 || order > kMaxOrder) return fail("order must be in [1, 24]");
  if (stride < 1 || order * stride > kMaxSpan) {
    return fail("stride must be >= 1 and order * stride <= 192");
  }
  if (!(rls_forgetting > 0.9 && rls_forgetting <= 1.0)) {
    return fail("rls_forgetting must be in (0.9, 1]");
  }
  if (!(rls_max_trace > 0.0)) return fail("rls_max_trace must be positive");
  if (!(nlms_step > 0.0 && nlms_step < 2.0)) return fail("nlms_step must be in (0, 2)");
  if (!(blend_time_constant_s > 0.0)) return fail("blend_time_constant_s must be positive");
  return NestedIsValid(analog, "analog", why);
}

MotionPredictor::MotionPredictor(const MotionPredictorOptions& options) : options_(options) {
  ThrowUnlessValid(options_, "MotionPredictorOptions");
  const int n = CrossAxis() ? 3 * options_.order : options_.order;
  for (int a = 0; a < 3; ++a) {
    w_[a] = Weights::Zero(n);
    P_[a] = Covariance::Identity(n, n) * (options_.rls_max_trace / n);
  }
  if (UsesAnalogues(options_.method)) analog_.emplace(options_.analog, 3 * options_.order);
}

bool MotionPredictor::CrossAxis() const {
  return options_.rls_cross_axis && options_.method != PredictionMethod::kNlms;
}

MotionPredictor::Weights MotionPredictor::Features(int64_t k, int axis, bool cross_axis) const {
  const int st = options_.stride;
  if (!cross_axis) {
    Weights x(options_.order);
    for (int m = 0; m < options_.order; ++m) {
      x[m] = At(k - m * st).p_mm[axis] - At(k - (m + 1) * st).p_mm[axis];
    }
    return x;
  }
  Weights x(3 * options_.order);
  for (int m = 0; m < options_.order; ++m) {
    x.segment<3>(3 * m) = At(k - m * st).p_mm - At(k - (m + 1) * st).p_mm;
  }
  return x;
}

Eigen::Vector3d MotionPredictor::Linear(int64_t k) const {
  const Eigen::Vector3d p = At(k).p_mm;
  if (k < LinearSpan()) return p;  // not enough steps yet: hold
  const bool cross = CrossAxis();
  // The steps of all three axes: RLS's input across the axes, and the analogues' state.
  const Weights shared = cross || analog_ ? Features(k, 0, true) : Weights();
  Eigen::Vector3d rls_mm = Eigen::Vector3d::Zero();
  if (options_.method != PredictionMethod::kAnalog) {
    for (int a = 0; a < 3; ++a) rls_mm[a] = w_[a].dot(cross ? shared : Features(k, a, false));
  }
  Eigen::Vector3d analog_mm;
  // Until the analogues have their neighbours, RLS alone (kAnalog: hold).
  if (!analog_ || !analog_->Forecast(shared, &analog_mm)) return p + rls_mm;
  if (options_.method == PredictionMethod::kAnalog) return p + analog_mm;
  return p + 0.5 * (rls_mm + analog_mm);
}

void MotionPredictor::Learn(int64_t j, const Eigen::Vector3d& target_mm) {
  const Sample& s = At(j);
  if (options_.method == PredictionMethod::kBlend && j >= LinearSpan()) {
    // Score the two candidates on the prediction they made at j: their recent squared errors
    // and, for the least-squares weight, the running means of (target - alt) . (rls - alt) and
    // |rls - alt|^2, over the time constant and over a tenth of it.
    const double dt_s = s.t_s - At(j - 1).t_s;
    const double a = 1.0 - std::exp(-dt_s / options_.blend_time_constant_s);
    const double a_fast = 1.0 - std::exp(-dt_s / (0.1 * options_.blend_time_constant_s));
    const Eigen::Vector3d spread = s.linear_mm - s.alternative_mm;
    const double e[4] = {(s.linear_mm - target_mm).squaredNorm(),
                         (s.alternative_mm - target_mm).squaredNorm(),
                         (target_mm - s.alternative_mm).dot(spread), spread.squaredNorm()};
    if (!scored_) first_scored_t_s_ = s.t_s;
    for (int i = 0; i < 4; ++i) {
      blend_means_[i] = scored_ ? blend_means_[i] + a * (e[i] - blend_means_[i]) : e[i];
    }
    for (int i = 0; i < 2; ++i) {
      fast_sums_[i] = scored_ ? fast_sums_[i] + a_fast * (e[2 + i] - fast_sums_[i]) : e[2 + i];
    }
    scored_ = true;
    const auto least_squares = [](double cross_mm2, double spread_mm2) {
      return std::min(1.0, std::max(0.0, cross_mm2 / (spread_mm2 + 1e-12)));
    };
    if (s.t_s - first_scored_t_s_ < options_.blend_time_constant_s) {
      // A few scores are no measure: RLS gets no weight before one time constant of them.
      rls_weight_ = 0.0;
    } else if (options_.blend_least_squares) {
      // Trusted slowly, distrusted fast: where the motion changes (a hand-held target that
      // starts to move) RLS, trained on what came before, errs at once, and the weight of the
      // last 2 s took a tenth of a second to let go of it (1.9 mm off).
      rls_weight_ = std::min(least_squares(blend_means_[2], blend_means_[3]),
                             least_squares(fast_sums_[0], fast_sums_[1]));
    } else {
      rls_weight_ = blend_means_[1] / (blend_means_[0] + blend_means_[1] + 1e-12);
    }
  }
  if (j < LinearSpan()) return;
  const Eigen::Vector3d d = target_mm - s.p_mm;
  // The steps of all three axes, as in Linear: RLS's input across the axes, the analogues' state.
  const bool cross = CrossAxis();
  const Weights shared = cross || analog_ ? Features(j, 0, true) : Weights();
  if (analog_) {
    analog_->Learn(shared, d);
    if (options_.method == PredictionMethod::kAnalog) return;
  }
  // One RLS update of the weights of `axes` (all three share the input x and the covariance P).
  const auto rls = [this, &d](const Weights& x, Covariance* P, int first_axis, int axes) {
    const Weights Px = *P * x;
    const Weights g = Px / (options_.rls_forgetting + x.dot(Px));
    for (int a = first_axis; a < first_axis + axes; ++a) w_[a] += g * (d[a] - w_[a].dot(x));
    *P = (*P - g * Px.transpose()) / options_.rls_forgetting;
    const double trace = P->trace();
    if (trace > options_.rls_max_trace) *P *= options_.rls_max_trace / trace;
  };
  if (cross) {
    rls(shared, &P_[0], 0, 3);
    return;
  }
  for (int a = 0; a < 3; ++a) {
    const Weights x = Features(j, a, false);
    if (options_.method == PredictionMethod::kNlms) {
      const double e = d[a] - w_[a].dot(x);
      w_[a] += options_.nlms_step * e * x / (1e-6 + x.squaredNorm());
    } else {
      rls(x, &P_[a], a, 1);
    }
  }
}

bool MotionPredictor::Add(double t_s, const Eigen::Vector3d& W_p_m,
                          const Eigen::Vector3d* W_alternative_m) {
  if (!std::isfinite(t_s) || !W_p_m.allFinite()) return false;
  if (W_alternative_m && !W_alternative_m->allFinite()) return false;
  if (count_ > 0 && !(t_s > At(count_ - 1).t_s)) return false;
  Sample& s = At(count_);
  s.t_s = t_s;
  s.p_mm = kMm * W_p_m;
  s.alternative_mm = W_alternative_m ? Eigen::Vector3d(kMm * *W_alternative_m) : s.p_mm;
  ++count_;
  const bool linear = options_.method != PredictionMethod::kHold &&
                      options_.method != PredictionMethod::kConstantVelocity;
  if (linear) {
    // The past predictions whose time has come: their truth from the two samples around it.
    while (next_to_learn_ < count_ - 1 && At(next_to_learn_).t_s + options_.horizon_s <= t_s) {
      const int64_t j = next_to_learn_++;
      if (count_ - 1 - j + LinearSpan() + 1 >= kCapacity) continue;  // fell out of the ring
      const double t = At(j).t_s + options_.horizon_s;
      int64_t i = j + 1;
      while (At(i).t_s < t) ++i;  // At(i - 1).t_s < t <= At(i).t_s
      const Sample& b = At(i);
      const Sample& a = At(i - 1);
      const double u = (t - a.t_s) / (b.t_s - a.t_s);
      Learn(j, a.p_mm + std::min(1.0, std::max(0.0, u)) * (b.p_mm - a.p_mm));
    }
    s.linear_mm = Linear(count_ - 1);
  } else {
    s.linear_mm = s.p_mm;
  }
  return true;
}

Eigen::Vector3d MotionPredictor::Predict() const {
  if (count_ == 0) return Eigen::Vector3d::Zero();
  const int64_t k = count_ - 1;
  const Sample& s = At(k);
  switch (options_.method) {
    case PredictionMethod::kHold:
      return s.p_mm / kMm;
    case PredictionMethod::kConstantVelocity: {
      if (k == 0) return s.p_mm / kMm;
      const Sample& r = At(k - 1);
      return (s.p_mm + (s.p_mm - r.p_mm) * (options_.horizon_s / (s.t_s - r.t_s))) / kMm;
    }
    case PredictionMethod::kNlms:
    case PredictionMethod::kRls:
    case PredictionMethod::kAnalog:
    case PredictionMethod::kRlsAnalog:
      return s.linear_mm / kMm;
    case PredictionMethod::kBlend:
      return (rls_weight_ * s.linear_mm + (1.0 - rls_weight_) * s.alternative_mm) / kMm;
  }
  return s.p_mm / kMm;
}

Eigen::Vector3d MotionPredictor::LinearPrediction() const {
  if (count_ == 0) return Eigen::Vector3d::Zero();
  return At(count_ - 1).linear_mm / kMm;
}

}  // namespace mocomp
