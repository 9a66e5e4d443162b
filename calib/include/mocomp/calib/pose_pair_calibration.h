#ifndef MOCOMP_CALIB_POSE_PAIR_CALIBRATION_H_
#define MOCOMP_CALIB_POSE_PAIR_CALIBRATION_H_

#include <cmath>
#include <string>
#include <vector>

#include "mocomp/calib/pose_sigma_fields.h"
#include "mocomp/calib/rotation_spread.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"

namespace mocomp::calib {

// Robot-world/hand-eye from plain pose pairs, A_i X = Z B_i (the form of other tools and of the
// Tabb data set): A_i, B_i measured, X and Z unknown. Residual of a pair: Log((Z B_i)^-1 A_i X),
// its translation divided by sigma_m and its rotation by sigma_rad.
struct PosePairProblem {
  std::vector<Pose> A, B;
  // The per-axis noise of a pair's residual; with PosePairOptions::scale_from_data only where
  // the scale estimate starts.
  double sigma_m = 1e-3;
  double sigma_rad = 1e-3;
};

struct PosePairOptions {
  double huber_sigmas = 3.0;
  double outlier_sigmas = 5.0;  // a pair whose whitened residual norm exceeds this is flagged
  // The noise scale from the data: the solve is repeated with sigma_m and sigma_rad set from
  // the median residuals (a 3-D residual's norm has median 1.538 sigma for Gaussian noise),
  // robust to the outliers, until they change by less than 2 %. Otherwise the problem's
  // sigmas are taken as known (the time-offset search compares costs at one scale).
  bool scale_from_data = true;
  bool opencv_start = true;
  bool covariance = true;  // the sigmas of X and Z (PosePairSummary::sigma_X, sigma_Z)
  // Warn when the translation of X or Z is this many times less certain along its weakest
  // direction than across it (a direction the motions hardly determine).
  double max_sigma_ratio = 3.0;
  int max_iterations = 200;
  bool IsValid(std::string* why) const;
};

// How well a translation is determined in each direction: the principal axes of its 3 x 3
// covariance. NaN when the covariance could not be computed.
struct TranslationObservability {
  // Unit, in the parent frame of X or Z (X: the frame the A poses move; Z: their base).
  Eigen::Vector3d weakest_direction = Eigen::Vector3d::Constant(std::nan(""));
  double weakest_sigma_m = std::nan("");  // 1-sigma along it
  double across_sigma_m = std::nan("");   // the larger of the two 1-sigmas across it

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("weakest_direction", &weakest_direction);
    a->Visit("weakest_sigma_mm", &weakest_sigma_m, kMmPerM);
    a->Visit("across_sigma_mm", &across_sigma_m, kMmPerM);
  }
};

// The error of X and Z on pairs the fit did not see (CrossValidateAxZb): what to expect of new
// poses, where the fit's own residual flatters. NaN when not computed.
struct HeldOutError {
  int folds = 0;
  int pairs = 0;  // predicted
  double rms_translation_m = std::nan(""), rms_rotation_rad = std::nan("");

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("folds", &folds);
    a->Visit("pairs", &pairs);
    a->Visit("rms_mm", &rms_translation_m, kMmPerM);
    a->Visit("rms_deg", &rms_rotation_rad, kDegPerRad);
  }
};

struct PosePairSummary {
  bool converged = false;
  std::string start;
  Pose X = Pose::Identity(), Z = Pose::Identity();
  double rms_translation_m = 0.0, rms_rotation_rad = 0.0;
  std::vector<double> pair_translation_m, pair_rotation_rad;
  std::vector<int> outliers;
  // The scale the residuals were whitened with (fitted when scale_from_data), and each pair's
  // whitened residual norm sqrt((d_t / sigma_m)^2 + (d_r / sigma_rad)^2).
  double sigma_m = 0.0, sigma_rad = 0.0;
  int scale_iterations = 0;
  std::vector<double> pair_normalised;
  // How well the A and the B poses excite rotation (X and Z are observable only through it),
  // and the warnings of both, naming the missing motion.
  RotationSpread a_spread, b_spread;
  // 1-sigma of X and of Z: [x, y, z (m); rotation about x, y, z (rad, of the frame itself:
  // R = R_estimate Exp(dtheta), see QuaternionManifold)],
  // from the Ceres covariance at the fitted noise scale (the residuals are whitened with it);
  // NaN when it could not be computed.
  Vector6d sigma_X = Vector6d::Constant(std::nan("")), sigma_Z = Vector6d::Constant(std::nan(""));
  TranslationObservability X_translation, Z_translation;
  // The condition number of the correlation matrix of X and Z's 12 parameters (unit-free: 1 when
  // the data determine them independently, large when some combination is hardly determined;
  // infinite when one is not at all); NaN without the covariance.
  double condition_number = std::nan("");
  // Filled by the caller from CrossValidateAxZb (SolveAxZb does not: it is k more solves).
  HeldOutError held_out;
  std::vector<std::string> warnings;

  // The result's keys (the YAML of `mocomp calibrate --a-poses`, and the dict of Python's
  // calib.SolveAxZb), in mm and deg. Written, not read.
  template <class Archive>
  void Serialize(Archive* a) {
    std::string relation = "A_i X = Z B_i";
    a->Visit("relation", &relation);
    a->Visit("X", &X);
    a->Visit("Z", &Z);
    PoseSigmaFields sigma_of_X{&sigma_X}, sigma_of_Z{&sigma_Z};
    a->Visit("sigma_X", &sigma_of_X);
    a->Visit("sigma_Z", &sigma_of_Z);
    // The least determined direction of each translation (a motion the poses lack).
    a->Visit("X_translation", &X_translation);
    a->Visit("Z_translation", &Z_translation);
    a->Visit("condition_number", &condition_number);
    // Pairs predicted by a fit that did not see them (k contiguous folds).
    a->Visit("held_out", &held_out);
    a->Visit("residual_rms_mm", &rms_translation_m, kMmPerM);
    a->Visit("residual_rms_deg", &rms_rotation_rad, kDegPerRad);
    int num_pairs = static_cast<int>(pair_translation_m.size());
    a->Visit("pairs", &num_pairs);
    a->Visit("outlier_pairs", &outliers);
    // Each outlier's whitened residual norm: how far it stands out, at the scale below.
    std::vector<double> normalised;
    for (int i : outliers) normalised.push_back(pair_normalised[static_cast<size_t>(i)]);
    a->Visit("outlier_normalised_residuals", &normalised);
    a->Visit("pair_sigma_mm", &sigma_m, kMmPerM);
    a->Visit("pair_sigma_deg", &sigma_rad, kDegPerRad);
    a->Visit("scale_iterations", &scale_iterations);
    // How well the poses excite rotation: X and Z are observable only through it.
    a->Visit("a_rotations", &a_spread);
    a->Visit("b_rotations", &b_spread);
    a->Visit("warnings", &warnings);
    a->Visit("start", &start);
    a->Visit("converged", &converged);
  }
};

// Throws std::invalid_argument for fewer than 3 pairs, A and B of different sizes, or
// non-finite poses.
PosePairSummary SolveAxZb(const PosePairProblem& problem, const PosePairOptions& options = {});

// OpenCV's closed form (calibrateRobotWorldHandEye, method "shah" or "li") on A_i X = Z B_i.
bool ClosedFormAxZb(const std::vector<Pose>& A, const std::vector<Pose>& B,
                    const std::string& method, Pose* X, Pose* Z);

// RMS translation (m) and rotation (rad) of A_i X against Z B_i over the pairs.
std::pair<double, double> AxZbResidualRms(const PosePairProblem& problem, const Pose& X,
                                          const Pose& Z);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_POSE_PAIR_CALIBRATION_H_
