#ifndef MOCOMP_CORE_MOTION_MODEL_OPTIONS_H_
#define MOCOMP_CORE_MOTION_MODEL_OPTIONS_H_

// The OTS/IMU EKF's model of the target's motion: one prior or a bank of them, and the
// covariance matching of its process noise. A part of OtsImuEkfOptions, and what a simulated
// scenario's `filter:` section sets; both read and write it through its one Serialize.

#include <string>
#include <vector>

#include "mocomp/core/ekf_model.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/process_noise_scale.h"

namespace mocomp {

// One motion prior of a bank (MotionModelOptions::motion_bank): the model and the density of its
// prior, jerk (m/s^3/sqrt(Hz)) with kStateWithJerkPrior, snap (m/s^4/sqrt(Hz)) with
// kStateWithSnapPrior; unused with kImuInput.
struct MotionPrior {
  AccelerationModel model = AccelerationModel::kStateWithSnapPrior;
  double density = 3.0;
};

// The names of config files: "imu-input", "acceleration-state:J", "jerk-state:S" (J, S the
// densities). Parse returns false for anything else.
inline constexpr const char* kMotionPriorNames =
    "imu-input, acceleration-state:J or jerk-state:S (J, S > 0)";
std::string MotionPriorName(const MotionPrior& prior);
bool ParseMotionPrior(const std::string& name, MotionPrior* prior);
// A bank from its priors' names; on a bad name returns false and names it in *bad_name (*bank is
// then unchanged).
bool ParseMotionBank(const std::vector<std::string>& names, std::vector<MotionPrior>* bank,
                     std::string* bad_name);

inline constexpr int kMaxMotionBank = 8;

struct MotionModelOptions {
  // The accelerometer as the prediction's input (the paper) or as a measurement of an
  // acceleration state whose prior is white jerk of jerk_density (kStateWithJerkPrior) or, with
  // the jerk a state too, white snap of snap_density (kStateWithSnapPrior): the smaller, the
  // smoother the motion is assumed to be (jerk about 0.5 for hand-held motion, 0.05-0.1 for
  // breathing; snap about 3 for hand-held motion, 5 for fast, 300-3000 for DIODEM's).
  AccelerationModel acceleration_model = AccelerationModel::kImuInput;
  double jerk_density = 0.5;  // m/s^3/sqrt(Hz)
  double snap_density = 3.0;  // m/s^4/sqrt(Hz)
  // A bank of priors from stiff to loose instead of the one above (empty: the one above). Each
  // prior runs as a filter of its own on the same samples (multiple-model adaptive estimation);
  // every frame weighs them by how well each predicted its markers (the likelihood of the
  // markers under each filter's prior, a marker outside the gate counted as at the gate), and
  // the output is the mixture of their estimates. No prior has to suit the motion: the weights
  // move to a loose one when the motion is fast and back to a stiff one when it is smooth.
  std::vector<MotionPrior> motion_bank;
  // The probability per frame that the motion changes to another prior of the bank (spread
  // evenly): the weights' memory, about 1 / (rate * p) frames; it keeps each weight above
  // p / size, so that no prior is locked out.
  double bank_switch_probability = 0.05;
  // While no frame has been fused for this long (s, from the newest fused frame's capture time
  // to the newest IMU sample), the bank's output is its first prior's filter alone, not the
  // mixture: the weights say how well each prior predicts the next frame, 17-33 ms ahead, not
  // how it coasts through a gap, where a stiff prior that held the weight at rest drifts
  // (docs/tracking.md). List first the prior to coast on; 0 keeps the mixture throughout.
  double bank_coast_after_s = 0.1;
  // Covariance matching of the motion's process noise (ProcessNoiseScale): the gyro's and the
  // accelerometer's noise densities (with kImuInput) or the gyro's and the prior's (jerk,
  // snap) are scaled by the square root of a factor that follows the frames' NIS, so that the
  // gains open when the motion is faster than the densities allow. Off by default
  // (time_constant_s = 0); recordings get it (io::RecordingFilterOptions).
  ProcessNoiseScaleOptions process_noise;

  bool IsValid(std::string* why) const;

  // The keys of a `filter:` section.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("acceleration_model", &acceleration_model);
    a->Visit("jerk_density", &jerk_density);
    a->Visit("snap_density", &snap_density);
    a->Visit("motion_bank", &motion_bank);
    a->Visit("bank_switch_probability", &bank_switch_probability);
    a->Visit("bank_coast_after_s", &bank_coast_after_s);
    a->Visit("process_noise_time_constant_s", &process_noise.time_constant_s);
    a->Visit("process_noise_max_scale", &process_noise.max_scale);
    a->Visit("process_noise_nis_deadband", &process_noise.nis_deadband);
  }
};

template <>
struct FieldNames<AccelerationModel> {
  static bool Parse(const std::string& name, AccelerationModel* m) {
    return ParseAccelerationModel(name, m);
  }
  static std::string Name(const AccelerationModel& m) { return AccelerationModelName(m); }
  static const char* Expected() { return AccelerationModelNames(); }
};

template <>
struct FieldNames<MotionPrior> {
  static bool Parse(const std::string& name, MotionPrior* p) { return ParseMotionPrior(name, p); }
  static std::string Name(const MotionPrior& p) { return MotionPriorName(p); }
  static const char* Expected() { return kMotionPriorNames; }
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_MOTION_MODEL_OPTIONS_H_
