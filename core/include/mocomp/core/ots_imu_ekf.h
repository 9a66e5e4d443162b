#ifndef MOCOMP_CORE_OTS_IMU_EKF_H_
#define MOCOMP_CORE_OTS_IMU_EKF_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocomp/core/delayed_state_buffer.h"
#include "mocomp/core/ekf_model.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/imu_setup.h"
#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/motion_model_options.h"
#include "mocomp/core/ots_setup.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/process_noise_scale.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp {

// The motion model (its acceleration model, prior densities, bank and process-noise matching) is
// the MotionModelOptions base, which a simulated scenario's filter section sets alone.
struct OtsImuEkfOptions : MotionModelOptions {
  // The IMU: its rate (which sizes the buffer), noise densities (positive here) and bias walks.
  ImuSetup imu;
  // The OTS: its latency (either sign), per-marker noise (noise must be positive here) and the
  // quality below which a marker counts as not seen.
  OtsSetup ots;
  // Chi-square gate per marker (3 dof); 16.27 keeps 99.9 % of good markers.
  double gate_chi2 = 16.27;
  // How far back (s) delayed frames can be fused, at least: the buffer always spans the latency
  // and 0.1 s more (BufferSpan(), latency_span.h), so only a longer span needs setting.
  double buffer_s = 0.25;
  // After this many frames in a row whose 3+ usable markers the gate all rejected, the estimate
  // is taken as lost (a jerk prior too stiff for the motion, a knock beyond the IMU's range)
  // and the filter starts again from the frame's point-set fit, keeping its biases. A
  // reflection replaces one marker; it does not move all of them. 0: never. 15 is 0.25 s at
  // 60 Hz, when the safety supervisor already holds for want of a fused frame: the robot is at
  // rest before the estimate jumps.
  int reacquire_after_frames = 15;
  // When most of a frame's usable markers lie outside the gate, the state's covariance is
  // inflated before the frame is given up: the motion states' (pose, velocity, acceleration,
  // jerk; not the biases) by 4, 16, 64, ... times in variance, up to this factor, until most
  // markers pass, and the frame is fused. A rate too low for the motion (an impact between two
  // 40 Hz IMU samples) leaves the state a few millimetres off with a covariance of tenths of
  // one, and gating the frames that would correct it lets the error grow until the estimate is
  // lost. 1e4: sigmas up to 100 times what the filter holds; what lies beyond is gated, and the
  // frame that would restart the filter (reacquire_after_frames) restarts it rather than
  // inflate. A frame of one or two markers (which cannot outvote a reflection) inflates from
  // the second frame in a row outside the gate, and not the orientation's. 1: never inflate.
  double max_covariance_inflation = 1e4;
  // The target: its marker geometry in O, and the IMU pose on it.
  MarkerBody target;
  Pose O_T_U = Pose::Identity();
  Eigen::Vector3d W_g{0.0, 0.0, -9.81};  // gravity in W (the OTS world is not level)
  // Initial standard deviations (the pose comes from the point-set fit of the first frame).
  double init_sigma_p_m = 1e-3;
  double init_sigma_theta_rad = 0.02;
  double init_sigma_v_mps = 0.5;
  double init_sigma_ba_mps2 = 0.1;
  double init_sigma_bw_radps = 0.01;
  double init_sigma_a_mps2 = 1.0;  // with the acceleration as a state
  double init_sigma_j_mps3 = 5.0;  // kStateWithSnapPrior only

  // The initial standard deviations of the paper's error states [dp, dtheta, dv, db_a, db_w].
  Vector15d InitialSigmas() const;
  // The span (s) of the delayed-state buffer: LatencySpan(ots.latency_s, buffer_s).
  double BufferSpan() const;
  bool IsValid(std::string* why) const;

  // The keys of a session's config.yaml, by section (io/session_io.cc): `ots:` (ots.Serialize),
  // `imu:` (imu.Serialize) and `filter:`.
  template <class Archive>
  void SerializeFilter(Archive* a) {
    MotionModelOptions::Serialize(a);
    a->Visit("gate_chi2", &gate_chi2);
    a->Visit("reacquire_after_frames", &reacquire_after_frames);
    a->Visit("max_covariance_inflation", &max_covariance_inflation);
    a->Visit("buffer_s", &buffer_s);
    a->Visit("init_sigma_p_m", &init_sigma_p_m);
    a->Visit("init_sigma_theta_rad", &init_sigma_theta_rad);
    a->Visit("init_sigma_v_mps", &init_sigma_v_mps);
    a->Visit("init_sigma_ba_mps2", &init_sigma_ba_mps2);
    a->Visit("init_sigma_bw_radps", &init_sigma_bw_radps);
    a->Visit("init_sigma_a_mps2", &init_sigma_a_mps2);
    a->Visit("init_sigma_j_mps3", &init_sigma_j_mps3);
  }
};

// What became of an OTS frame.
enum class FrameResult {
  kFused,           // one or more markers updated the filter
  kInitialised,     // the filter started from this frame (3+ markers)
  kReacquired,      // the filter started again from this frame (see reacquire_after_frames)
  kNoUsableMarker,  // all markers dropped (quality, NaN) or gated
  kWaitingForInit,  // fewer than 3 markers before initialisation
  kTooOld,          // older than the buffer
  kOutOfOrder,      // physical time not after the last fused frame (also duplicates)
  kPending,         // newer than the newest IMU sample: kept until the IMU catches up
  kNotFinite,
};

struct OtsImuEkfCounters {
  int64_t imu_samples = 0;
  int64_t imu_rejected = 0;  // NaN, time not increasing
  int64_t frames_fused = 0;
  int64_t frames_too_old = 0;
  int64_t frames_out_of_order = 0;
  int64_t frames_pending_dropped = 0;
  int64_t frames_without_markers = 0;
  int64_t markers_used = 0;
  int64_t markers_dropped = 0;  // quality below the threshold, NaN, unknown index
  int64_t markers_gated = 0;    // rejected by the chi-square gate (outliers)
  int64_t reacquisitions = 0;   // restarts from a frame after the estimate was lost
  int64_t frames_inflated = 0;  // fused after inflating the covariance (max_covariance_inflation)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("imu_samples", &imu_samples);
    a->Visit("imu_rejected", &imu_rejected);
    a->Visit("frames_fused", &frames_fused);
    a->Visit("frames_too_old", &frames_too_old);
    a->Visit("frames_out_of_order", &frames_out_of_order);
    a->Visit("frames_pending_dropped", &frames_pending_dropped);
    a->Visit("frames_without_markers", &frames_without_markers);
    a->Visit("markers_used", &markers_used);
    a->Visit("markers_dropped", &markers_dropped);
    a->Visit("markers_gated", &markers_gated);
    a->Visit("reacquisitions", &reacquisitions);
    a->Visit("frames_inflated", &frames_inflated);
  }
};

// The tightly coupled OTS/IMU error-state Kalman filter of paper IV: IMU samples drive the
// prediction (the gyro always; the accelerometer as an input or as a measurement of the
// acceleration state, see AccelerationModel), every visible marker is a 3-D measurement
// W_p_j = W_p_U + W_R_U U_p_j, delayed frames are fused at their physical time and the filter
// re-propagates to the newest IMU sample, so the output is latency compensated at the IMU rate.
// With options.motion_bank the filter is a bank of such filters, one per prior, and its output
// (state, covariance, pose) is their mixture (motion_bank.cc).
//
// AddImu and AddOtsFrame do not allocate and do not throw; bad input is counted. Like Eigen's
// objects, one filter is not to be used from two threads at once, not even its const methods:
// with a bank, covariance() forms the mixture's covariance when first asked for after a step.
class OtsImuEkf {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit OtsImuEkf(const OtsImuEkfOptions& options);

  // Predicts to the sample's time. False when the sample is rejected (NaN, time not increasing).
  bool AddImu(const ImuSample& sample);

  // Fuses (or initialises from) a frame of the target's markers.
  FrameResult AddOtsFrame(const OtsFrame& frame);

  bool initialised() const { return initialised_; }
  // Time of the newest state (the newest IMU sample), s.
  double time_s() const;
  const EkfState& state() const;
  // The error-state covariance [dp, dtheta, dv, db_a, db_w, da, dj] (see EkfState).
  const Matrix21d& covariance() const;
  // The latency-compensated target pose W_T_O = W_T_U * U_T_O at time_s().
  Pose W_T_O() const;
  // The position of O's origin (m, in W) at last_fused_time_s() as the filter held it after
  // fusing that frame: not predicted across the latency (a respiratory model learns from it).
  // With a bank the members' mixture. The newest position while not initialised or when that
  // time has left the buffer.
  Eigen::Vector3d W_p_O_AtLastFrame() const;
  // The NIS of the last fused frame (sum over its markers) and its degrees of freedom.
  double last_nis() const { return last_nis_; }
  int last_nis_dof() const { return last_nis_dof_; }
  double last_fused_time_s() const { return last_fused_t_; }
  // The factor on the motion's process-noise covariance (1 with process_noise off).
  double process_noise_scale() const { return noise_scale_.scale(); }
  // The factors on the markers' noise covariance across and along the line of sight (1 with
  // process_noise off; without camera centres the two are one factor on the whole).
  double marker_noise_scale_lateral() const { return noise_scale_.marker_noise_scale_lateral(); }
  double marker_noise_scale_along() const { return noise_scale_.marker_noise_scale_along(); }
  const OtsImuEkfCounters& counters() const { return counters_; }
  const OtsImuEkfOptions& options() const { return options_; }

  // The newest angular rate of U without the gyro bias (rad/s, in U).
  Eigen::Vector3d AngularRate() const;

  // Marker position predicted for marker j at the newest state (m, in W).
  Eigen::Vector3d PredictMarker(int j) const;

  // With a motion bank: the weight of each prior (in the order of options().motion_bank) after
  // the last frame; empty without one.
  const std::vector<double>& bank_weights() const { return bank_weights_; }

 private:
  using Entry = EkfBufferEntry;

  // A bank's member: the options of one prior of the bank (motion_bank empty).
  OtsImuEkf(const OtsImuEkfOptions& options, const MotionPrior& prior);
  const Entry& Newest() const;
  // The bank's AddImu and AddOtsFrame: each member takes the sample or frame, the weights follow
  // the members' likelihoods of the frame and Mix() sets the output.
  bool BankAddImu(const ImuSample& sample);
  FrameResult BankAddOtsFrame(const OtsFrame& frame);
  void Mix();
  // No frame fused for bank_coast_after_s: the output is the first prior's filter alone.
  bool BankCoasting() const;
  // The mixture's covariance, formed when asked for (most steps only need the pose).
  void MixCovariance() const;
  // The log-likelihood of the frame's usable markers under the prior e, fused one after the
  // other (the joint likelihood), each NIS capped at the gate (an outlier costs as much as a
  // marker at the gate, the same for every member). Fuse accumulates the same on its way when
  // it updates with the frame as it came; this is for the frames it inflates or gates.
  double FrameLogLikelihood(const OtsFrame& frame, const Entry& e) const;

  // Predicts from `from` to `to` (whose time, inputs and imu_sample are set), then fuses the
  // accelerometer of `to` when it is a sample and the acceleration is a state.
  void Propagate(const Entry& from, Entry* to) const;
  void FuseAccelerometer(Entry* e) const;
  // noise_q_ from the options and noise_scale_.
  void ScaleProcessNoise();
  bool Initialise(const OtsFrame& frame, double t_phys);
  // An entry at t_s in [before.t_s, after->t_s] (after null: at before) with the IMU inputs
  // interpolated there: where a frame splits an IMU interval. Not an IMU sample.
  static Entry InputsAt(const Entry& before, const Entry* after, double t_s);
  // Sets e's pose to W_T_O, its velocity and acceleration to zero and its covariance to the
  // initial one; the biases stay.
  void StartFrom(const Pose& W_T_O, Entry* e) const;
  FrameResult Fuse(const OtsFrame& frame, double t_phys);
  // A marker against the state of e: the innovation, P H^T, S^-1 and the NIS.
  struct MarkerInnovation {
    Eigen::Vector3d r;
    Eigen::Matrix<double, 21, 3> PHt;
    Eigen::Matrix3d S_inv;
    double nis = 0.0;
  };
  MarkerInnovation Innovate(const Entry& e, const MarkerObservation& o) const;
  // The marker noise's covariance at W_p, scaled by the noise scale's marker factors.
  Eigen::Matrix3d MarkerNoiseCovariance(const Eigen::Vector3d& W_p) const;
  // One marker's term of FrameLogLikelihood, without the constant 3 log(2 pi).
  static double MarkerLogLikelihood(const MarkerInnovation& in, double gate_chi2);
  // More than half of the frame's usable markers outside the gate of the state e (false when
  // none is usable); *usable_markers, when given, is their count.
  // *capped_nis_sum, when given, is the sum of their NIS against e, each capped at the gate.
  bool MostMarkersOutsideTheGate(const OtsFrame& frame, const Entry& e,
                                 int* usable_markers = nullptr,
                                 double* capped_nis_sum = nullptr) const;
  // Inflates e's motion covariance until most of the frame's markers pass the gate (true), or
  // leaves it as it was (false): see max_covariance_inflation.
  bool InflateUntilMostMarkersPass(const OtsFrame& frame, int usable_markers, Entry* e) const;
  void RepropagateFrom(int k);
  void ProcessPending();

  OtsImuEkfOptions options_;
  std::vector<Eigen::Vector3d> U_markers_;  // marker j in U
  Pose U_T_O_;
  MarkerNoiseModel noise_;
  EkfProcessNoise noise_q_;  // the options' densities scaled by noise_scale_
  ProcessNoiseScale noise_scale_;
  DelayedStateBuffer buffer_;
  bool initialised_ = false;
  double last_fused_t_ = -1e300;
  double last_nis_ = 0.0;
  int last_nis_dof_ = 0;
  int gated_frames_in_a_row_ = 0;
  int outside_frames_in_a_row_ = 0;  // most markers outside the gate before any inflation
  std::vector<OtsFrame> pending_;    // reserved, bounded
  OtsImuEkfCounters counters_;
  // A bank's members, their weights and the mixture of their newest states; a member keeps the
  // likelihood of its last frame (NaN when the frame did not reach Fuse: pending, too old, ...).
  std::vector<OtsImuEkf> bank_;
  std::vector<double> bank_weights_;
  mutable Entry mixed_;
  mutable bool mixed_covariance_stale_ = false;
  std::array<Vector21d, kMaxMotionBank> mixed_dx_;  // each member's state minus the mixture's
  // The weights the mixture was formed with (the bank's, or all on the first prior while
  // coasting); its covariance, formed later, takes the same.
  std::array<double, kMaxMotionBank> mixed_weights_{};
  bool in_bank_ = false;
  double last_log_likelihood_ = 0.0;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_OTS_IMU_EKF_H_
