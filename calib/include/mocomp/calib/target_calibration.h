#ifndef MOCOMP_CALIB_TARGET_CALIBRATION_H_
#define MOCOMP_CALIB_TARGET_CALIBRATION_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/calib/pose_sigma_fields.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::calib {

// Calibration of the target platform from a session in which it is moved by hand (issue 4):
// what the EKF needs besides the IMU noise.
struct TargetCalibrationOptions {
  // The marker geometry is unknown: the markers' positions in U are estimated and O is defined
  // by the first three markers (origin at marker 0, x towards marker 1, z normal to the plane of
  // markers 0, 1, 2). Otherwise the session's geometry in O is kept and O_T_U estimated.
  bool estimate_geometry = false;
  // The OTS latency is searched within this of the session's (s), to this tolerance (s).
  bool estimate_latency = true;
  double latency_search_s = 0.04;
  double latency_tolerance_s = 2e-4;
  // The start of O_T_U's rotation comes from the gyro against the rates the markers show
  // (Kabsch), unless the session's O_T_U is to be trusted as the start.
  bool rotation_from_rates = true;
  int max_iterations = 50;
  // The sigmas from a parametric bootstrap of this many replicates, 0 or at least 2 (0: from the
  // covariance and the cost's curvature only). Over 100 simulated seeds 71 / 95 % of O_T_U's
  // errors fell inside 1 / 2 of the bootstrap's sigmas, 73 / 96 % of gravity's and 70 / 96 % of
  // the latency's (the covariance's: 69 / 94, 66 / 93 and 67 / 95 %; docs/calibration.md). The
  // bootstrap does not rest on the problem being linear, which it is not quite at the simulated
  // noise (the lever arm's sigma 1.3-1.7 times the covariance's). Each replicate costs three
  // solves, spread over the machine's cores.
  int bootstrap_replicates = 20;
  uint64_t bootstrap_seed = 1;

  bool IsValid(std::string* why) const;
};

struct TargetCalibrationSummary {
  bool converged = false;
  MarkerBody target;                              // the marker geometry in O (m)
  Pose O_T_U = Pose::Identity();                  // the IMU on the target
  Eigen::Vector3d W_g = Eigen::Vector3d::Zero();  // gravity in the OTS world (m/s^2)
  double latency_s = 0.0;
  // 1 sigma: O_T_U as [x, y, z (m); rotation (rad) about U's x, y, z, d in O_R_U Exp(d)], each
  // marker in O (m), W_g (m/s^2, its norm is held at the session's), the latency (s).
  Vector6d sigma_O_T_U = Vector6d::Constant(std::nan(""));
  std::vector<Eigen::Vector3d> sigma_markers_m;
  Eigen::Vector3d sigma_W_g = Eigen::Vector3d::Constant(std::nan(""));
  double sigma_latency_s = std::nan("");
  // Where the sigmas above come from: "bootstrap" (the replicates' RMS about the solution) or
  // "covariance" (ceres::Covariance at the solution, the latency's from the cost's curvature).
  std::string sigma_method = "covariance";
  int bootstrap_replicates = 0;  // those that converged
  // The covariance's sigmas, kept beside the bootstrap's for comparison (same units).
  Vector6d covariance_sigma_O_T_U = Vector6d::Constant(std::nan(""));
  Eigen::Vector3d covariance_sigma_W_g = Eigen::Vector3d::Constant(std::nan(""));
  double curvature_sigma_latency_s = std::nan("");
  double marker_rms_m = 0.0;  // marker residuals at the solution, outliers left out
  int markers_gated = 0;      // outliers (reflections) left out
  int states = 0;
  std::vector<std::string> warnings;
  std::string message;

  // The result's keys (the YAML of `mocomp calibrate --target-session`, and the dict of Python's
  // calib.CalibrateTarget): the geometry as a session's `bodies:` has it, sigmas in mm, deg and
  // ms. Written, not read.
  template <class Archive>
  void Serialize(Archive* a) {
    auto body = FieldGroup{[this](auto* b) { b->Visit("markers", &target.markers); }};
    auto bodies = FieldGroup{[&body](auto* b) { b->Visit("target", &body); }};
    a->Visit("bodies", &bodies);
    a->Visit("O_T_U", &O_T_U);
    a->Visit("W_g", &W_g);
    a->Visit("latency_s", &latency_s);
    PoseSigmaFields sigma_U{&sigma_O_T_U};
    a->Visit("sigma_O_T_U", &sigma_U);
    a->Visit("sigma_markers_mm", &sigma_markers_m, kMmPerM);
    a->Visit("sigma_W_g", &sigma_W_g);
    a->Visit("sigma_latency_ms", &sigma_latency_s, kMsPerS);
    a->Visit("sigma_method", &sigma_method);
    a->Visit("bootstrap_replicates", &bootstrap_replicates);
    PoseSigmaFields covariance_sigma_U{&covariance_sigma_O_T_U};
    a->Visit("covariance_sigma_O_T_U", &covariance_sigma_U);
    a->Visit("covariance_sigma_W_g", &covariance_sigma_W_g);
    a->Visit("curvature_sigma_latency_ms", &curvature_sigma_latency_s, kMsPerS);
    a->Visit("marker_rms_mm", &marker_rms_m, kMmPerM);
    a->Visit("markers_gated", &markers_gated);
    a->Visit("states", &states);
    a->Visit("converged", &converged);
    a->Visit("message", &message);
    a->Visit("warnings", &warnings);
  }
};

// One Ceres problem over the session (the smoother's states, IMU preintegration, every marker)
// with the target's parameters as unknowns, started from the session's setup (and the rotation
// from the rates); outliers gated at the session's latency; the latency by a search on the
// problem's cost, then the outliers gated again there (a start far off gates the markers that
// disagree with it), refined by the vertex of the parabola through the cost at the search's
// result and 2 ms either side. Standard deviations from a parametric bootstrap
// (options.bootstrap_replicates), or from the problem's covariance (ceres::Covariance) and, for
// the latency, the cost's curvature.
// Throws std::invalid_argument for invalid options or a session without usable frames.
TargetCalibrationSummary CalibrateTarget(const TrackingSession& session,
                                         const TargetCalibrationOptions& options = {});

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_TARGET_CALIBRATION_H_
