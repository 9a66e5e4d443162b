#ifndef MOCOMP_CALIB_ROBOT_WORLD_HAND_EYE_H_
#define MOCOMP_CALIB_ROBOT_WORLD_HAND_EYE_H_

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/calib/pose_sigma_fields.h"
#include "mocomp/core/calibration_sample.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp::calib {

// Robot-world/hand-eye registration, W_T_M = W_T_B * Bk_T_H(q) * H_T_M, from the marker
// points of a calibration session.
struct RobotWorldHandEyeOptions {
  // Huber loss scale on the whitened residual (in sigmas): markers further out count linearly.
  double huber_sigmas = 3.0;
  // A sample with a marker further than this from its prediction (Mahalanobis distance in the
  // marker's noise) is flagged as an outlier; 5 is passed by chance once in 10^5 markers.
  double outlier_sigmas = 5.0;
  // The tracker's noise scale from the data: the solve is repeated with the session's noise
  // (noise_lateral_m, noise_along_m, their ratio kept) times a factor from the median whitened
  // marker residual (a 3-D Gaussian residual's norm has median 1.538 sigma), robust to the
  // outliers, until it changes by less than 2 %; the Huber loss, the outlier test and the sigmas
  // then use the data's scale. Off: the session's noise is taken as known.
  bool scale_from_data = true;
  // Start from OpenCV's closed-form calibrateRobotWorldHandEye (SHAH); our own fallback
  // (H_T_M = identity, W_T_B from the first sample) when that fails or is not wanted.
  bool opencv_start = true;
  int max_iterations = 100;
  // Standard deviations above these mark a parameter as not determined by the data.
  double max_sigma_m = 5e-3;
  double max_sigma_rad = 0.05;
  // The distributed error model: corrections of a, alpha, d and the joint offset of every joint
  // as unknowns too, with zero-mean Gaussian priors of these standard deviations. Corrections the
  // data cannot see while W_T_B and H_T_M are free (for a serial arm: the first joint's offset
  // and d, the last joint's four; more with degenerate data) are held at zero and named.
  bool estimate_kinematics = false;
  double prior_dh_length_m = 0.5e-3;
  double prior_dh_angle_rad = 0.05 * M_PI / 180.0;

  bool IsValid(std::string* why) const;
};

// Markers predicted by a registration fitted without their samples
// (CrossValidateRobotWorldHandEye).
struct MarkerHeldOutError {
  int folds = 0;  // 0: not computed
  int samples = 0;
  int markers = 0;
  double rms_m = std::nan("");

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("folds", &folds);
    a->Visit("samples", &samples);
    a->Visit("markers", &markers);
    a->Visit("rms_mm", &rms_m, kMmPerM);
  }
};

// One joint's corrections of a, alpha, d and the joint offset (m, rad).
struct DhCorrection {
  double da_m = 0.0, dalpha_rad = 0.0, dd_m = 0.0, dtheta_rad = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("da_mm", &da_m, kMmPerM);
    a->Visit("dalpha_deg", &dalpha_rad, kDegPerRad);
    a->Visit("dd_mm", &dd_m, kMmPerM);
    a->Visit("dtheta_deg", &dtheta_rad, kDegPerRad);
  }
};

// A joint's corrections and their 1-sigma, as the result lists them (joints from 1).
struct JointCorrection {
  int joint = 0;
  DhCorrection value, sigma;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("joint", &joint);
    value.Serialize(a);
    a->Visit("sigma", &sigma);
  }
};

// A sample's marker residual RMS and whether it was flagged an outlier.
struct SampleResidual {
  int sample = 0;
  double rms_m = 0.0;
  bool outlier = false;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("sample", &sample);
    a->Visit("rms_mm", &rms_m, kMmPerM);
    a->Visit("outlier", &outlier);
  }
};

struct RobotWorldHandEyeSummary {
  bool converged = false;
  std::string start;  // "opencv-shah" or "fallback"
  std::string message;
  Pose W_T_B = Pose::Identity();
  Pose H_T_M = Pose::Identity();
  // 1-sigma of [x, y, z (m); rotation about x, y, z (rad, of the frame itself:
  // R = R_estimate Exp(dtheta), see QuaternionManifold)]: the
  // inverse of the whitened Gauss-Newton information J^T J at the solution, on the directions
  // the data determine (the others are named in `warnings` and left out).
  Vector6d sigma_W_T_B = Vector6d::Constant(std::nan(""));
  Vector6d sigma_H_T_M = Vector6d::Constant(std::nan(""));
  Eigen::Matrix<double, 12, 12> correlation = Eigen::Matrix<double, 12, 12>::Identity();
  double rms_residual_m = 0.0;
  double max_residual_m = 0.0;
  std::vector<double> sample_rms_m;
  std::vector<int> outlier_samples;
  std::vector<std::string> warnings;  // too few samples, unobservable or poorly determined parts
  // The factor on the session's marker noise the data gave (1 without scale_from_data), and the
  // solves it took.
  double noise_scale = 1.0;
  int scale_iterations = 1;
  int iterations = 0;
  // The kinematics that go with the registration: the session's chain plus the corrections
  // (the session's chain when estimate_kinematics is off).
  std::vector<DhJoint> chain;
  // With estimate_kinematics: [da (m), dalpha (rad), dd (m), dtheta (rad)] per joint, their
  // 1-sigma (0 for those held fixed) and the names of those held fixed.
  Eigen::VectorXd dh_correction, sigma_dh_correction;
  std::vector<std::string> fixed_kinematic_parameters;
  // Filled by the caller (CrossValidateRobotWorldHandEye), e.g. `mocomp calibrate`.
  MarkerHeldOutError held_out;

  // dh_correction and sigma_dh_correction (always of one size) per joint; empty without
  // estimate_kinematics.
  std::vector<JointCorrection> JointCorrections() const;
  std::vector<SampleResidual> SampleResiduals() const;

  // The result's keys (calibration.yaml, and the dict of Python's calib.SolveRobotWorldHandEye),
  // in mm and deg. Written, not read.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("W_T_B", &W_T_B);
    a->Visit("H_T_M", &H_T_M);
    PoseSigmaFields sigma_B{&sigma_W_T_B}, sigma_M{&sigma_H_T_M};
    a->Visit("sigma_W_T_B", &sigma_B);
    a->Visit("sigma_H_T_M", &sigma_M);
    std::string order =
        "W_T_B rotation xyz, W_T_B translation xyz, H_T_M rotation xyz, H_T_M translation xyz";
    a->Visit("correlation_order", &order);
    a->Visit("correlation", &correlation);
    if (dh_correction.size() > 0) {
      std::vector<JointCorrection> joints = JointCorrections();
      a->Visit("kinematic_corrections", &joints);
      a->Visit("kinematic_held_fixed", &fixed_kinematic_parameters);
    }
    a->Visit("residual_rms_mm", &rms_residual_m, kMmPerM);
    a->Visit("residual_max_mm", &max_residual_m, kMmPerM);
    // The factor on the session's marker noise that the residuals gave (robust scale).
    a->Visit("noise_scale", &noise_scale);
    a->Visit("scale_iterations", &scale_iterations);
    // Measured markers predicted by a fit that did not see their samples (contiguous folds).
    if (held_out.folds > 0) a->Visit("held_out", &held_out);
    std::vector<SampleResidual> samples = SampleResiduals();
    a->Visit("samples", &samples);
    a->Visit("outlier_samples", &outlier_samples);
    a->Visit("start", &start);
    a->Visit("converged", &converged);
    a->Visit("iterations", &iterations);
    a->Visit("message", &message);
    a->Visit("warnings", &warnings);
  }
};

// Solves one Ceres problem for W_T_B and H_T_M on the marker points of all samples, weighted by
// the tracker's noise, with a robust loss. Throws std::invalid_argument for bad input (no
// samples, a body with fewer than 3 markers, a joint vector of the wrong size, NaN joints).
RobotWorldHandEyeSummary SolveRobotWorldHandEye(const CalibrationSession& problem,
                                                const RobotWorldHandEyeOptions& options = {});

// OpenCV's closed-form calibrateRobotWorldHandEye (method "shah" or "li") on the marker-body
// poses fitted to each sample. False when OpenCV fails or gives non-finite poses.
bool ClosedFormRobotWorldHandEye(const CalibrationSession& problem, const std::string& method,
                                 Pose* W_T_B, Pose* H_T_M);

// The same problem with only the samples in [begin, end).
CalibrationSession SubsetOfSamples(const CalibrationSession& problem, size_t begin, size_t end);

// The marker prediction error (m, RMS over the markers) of a registration on samples, e.g.
// held out ones; with the session's kinematics, or with `chain` (e.g. a summary's corrected
// one) when given; `num_markers` gets how many markers it is over.
double MarkerPredictionRms(const CalibrationSession& problem, const Pose& W_T_B, const Pose& H_T_M,
                           const std::vector<DhJoint>* chain = nullptr, int* num_markers = nullptr);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_ROBOT_WORLD_HAND_EYE_H_
