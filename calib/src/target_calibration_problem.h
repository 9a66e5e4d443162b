#ifndef MOCOMP_CALIB_TARGET_CALIBRATION_PROBLEM_H_
#define MOCOMP_CALIB_TARGET_CALIBRATION_PROBLEM_H_

// The target calibration's Ceres problem (internal to calib): the smoother's states over the
// session's frames, IMU preintegration with gravity, every marker, and the target's parameters.

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mocomp/calib/target_calibration.h"
#include "mocomp/calib/windowed_smoother.h"  // SmoothedState
#include "mocomp/core/marker_noise_model.h"

namespace mocomp::calib::internal {

// O defined by three markers in U: origin at m0, x towards m1, z normal to the plane.
Pose FrameFromMarkers(const Eigen::Vector3d& m0, const Eigen::Vector3d& m1,
                      const Eigen::Vector3d& m2);

// The target's parameters as Ceres blocks.
struct Params {
  double U_T_O[7] = {0, 0, 0, 0, 0, 0, 1};  // known geometry
  std::vector<std::array<double, 3>> U_p;   // unknown geometry
  double W_g[3] = {0, 0, -9.81};
};

// One frame's markers and which of them are left out.
struct Frame {
  double t_rx;
  std::vector<MarkerObservation> markers;
  std::vector<bool> gated;  // left out as outliers
};

// The calibration's Ceres problem over fixed frames, solved at a given latency.
class CalibrationProblem {
 public:
  CalibrationProblem(const TrackingSession& s, const TargetCalibrationOptions& o,
                     std::vector<Frame> frames, std::vector<SmoothedState> init,
                     double init_latency)
      : s_(s),
        o_(o),
        frames_(std::move(frames)),
        start_(std::move(init)),
        start_latency_(init_latency),
        noise_(s.filter.ots.noise_lateral_m, s.filter.ots.noise_along_m, s.filter.ots.W_cameras) {}

  // Solves at a latency, from `start` and the last converged solve's states (moved along their
  // velocity to the new latency); returns the final cost and the solution in *out.
  double Solve(double latency, const Params& start, Params* out, std::vector<SmoothedState>* states,
               bool covariance, TargetCalibrationSummary* sum, bool gate = false);

  // Puts every marker back, for a gate at a better latency.
  void ClearGate();

  const Eigen::MatrixXd& covariance() const { return cov_; }
  const std::vector<Frame>& frames() const { return frames_; }

 private:
  const TrackingSession& s_;
  const TargetCalibrationOptions& o_;
  std::vector<Frame> frames_;
  // The states the next solve starts from (the last converged solve's) and their latency.
  std::vector<SmoothedState> start_;
  double start_latency_;
  MarkerNoiseModel noise_;
  Eigen::MatrixXd cov_;
};

// O_T_U and the markers in O from the parameters.
void TargetFromParams(const Params& p, const TrackingSession& s, bool known, Pose* O_T_U,
                      std::vector<Eigen::Vector3d>* O_markers);

// The reported quantities from the parameters: O_T_U (its rotation as Log(R_ref^T R), the
// perturbation on the right of R_ref, as the sigmas are defined), then the markers in O.
Eigen::VectorXd Outputs(const Params& p, const TrackingSession& s, bool known,
                        const Eigen::Matrix3d& R_ref);

}  // namespace mocomp::calib::internal

#endif  // MOCOMP_CALIB_TARGET_CALIBRATION_PROBLEM_H_
