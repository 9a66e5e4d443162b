#ifndef MOCOMP_CALIB_WINDOWED_SMOOTHER_H_
#define MOCOMP_CALIB_WINDOWED_SMOOTHER_H_

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/sensor_samples.h"
#include "mocomp/core/tracking_estimate.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::calib {

struct WindowedSmootherOptions {
  // Length of the sliding window (s). Infinite: a batch over everything added, solved once in
  // Finish().
  double window_s = std::numeric_limits<double>::infinity();
  // States that leave the window are marginalised into a prior on the oldest state that stays
  // (Schur complement). false drops them with their information (only to show what the prior is
  // worth).
  bool marginalize = true;
  // In window mode the window is solved when a frame arrives at least this long after the last
  // solve (0: at every frame).
  double solve_every_s = 0.0;
  // Markers: Huber loss beyond this many sigmas; after a solve, markers whose squared whitened
  // residual exceeds gate_chi2 (3 dof; 16.27 keeps 99.9 % of good ones) are removed
  // (reflections that look like markers) and the problem is solved again: at once in a batch,
  // at the next step in a window.
  double huber_sigma = 3.0;
  double gate_chi2 = 16.27;
  // Iterations of the batch and the final solve.
  int max_iterations = 30;
  // Iterations of each solve of the window as it moves. One Gauss-Newton step per frame
  // suffices: a state is solved again at every frame it spends in the window (60 in a 1 s
  // window at 60 Hz) and leaves it converged, as in iSAM2, which relinearises once per update.
  // Six gave the same states to 2 micrometres at 1.5 times the cost. A step whose iteration
  // fails (the cost would rise) leaves the states where they were, for the next frame's.
  int max_iterations_per_step = 1;
  // Ceres stops when the cost changes by less than this fraction.
  double function_tolerance = 1e-6;
  int num_threads = 1;
  // The marginal covariance of each output state's pose (6 x 6, [dp, dtheta] of U), from the
  // information matrix of the states (block tridiagonal: exact in O(N)): in window mode when the
  // state leaves the window, in batch mode at the end.
  bool compute_covariance = true;

  bool batch() const { return !(window_s < std::numeric_limits<double>::infinity()); }
  bool IsValid(std::string* why) const;
};

// One smoothed state at an OTS frame's physical time (receive time minus latency).
struct SmoothedState {
  double t_s = 0.0;
  EkfState x;
  int markers_used = 0;
  // Covariance of [dp, dtheta] of U (right perturbation, as the EKF's); NaN when not computed.
  Matrix6d P_pose = Matrix6d::Constant(std::numeric_limits<double>::quiet_NaN());
};

struct WindowedSmootherSummary {
  int64_t states = 0;
  int64_t frames_skipped = 0;  // no usable marker, out of order, not covered by the IMU, NaN
  int64_t imu_rejected = 0;    // NaN, time not increasing
  int64_t markers_used = 0;
  int64_t markers_gated = 0;
  int64_t marginalized = 0;  // states that left the window
  int64_t solves = 0;
  int64_t iterations = 0;
  int64_t failed_solves = 0;  // Ceres reported no usable solution (the estimate is kept)
  double solve_time_s = 0.0;  // total wall time in Ceres
  double max_solve_time_s = 0.0;
  double final_cost = 0.0;  // of the last solve
  std::string BriefReport() const;
};

// A fixed-lag (window) or batch smoother of the target's IMU state (the EKF's state, paper eq.
// 13) at the OTS frame times: IMU preintegration between consecutive states, one residual per
// visible marker with a robust loss, the biases' random walk, and a marginalisation prior for
// the states that left the window. It sees past and future measurements, so it is the reference
// the causal EKF is checked against.
//
// Feed IMU samples and OTS frames in receive order; a frame whose physical time the IMU has not
// reached yet waits for it. Bad input (NaN, out-of-order samples or frames) is skipped and
// counted.
class WindowedSmoother {
 public:
  // Throws std::invalid_argument for invalid options.
  WindowedSmoother(const OtsImuEkfOptions& filter, const WindowedSmootherOptions& options);
  ~WindowedSmoother();
  WindowedSmoother(const WindowedSmoother&) = delete;
  WindowedSmoother& operator=(const WindowedSmoother&) = delete;

  bool AddImu(const ImuSample& sample);

  // Adds a state at the frame's physical time with its markers. The initial guess is
  // `initial_guess` when given, else the IMU prediction from the previous state, else (the
  // first state) the point-set fit of the frame. False when the frame is skipped (no usable
  // marker, not after the previous state, not covered by the IMU, too many frames waiting).
  bool AddFrame(const OtsFrame& frame, const EkfState* initial_guess = nullptr);

  // Solves the states in the window now.
  void Solve();

  // The final solve; returns every state: those that left the window (as estimated then) and
  // those still in it.
  std::vector<SmoothedState> Finish();

  // The states currently in the window, oldest first.
  std::vector<SmoothedState> WindowStates() const;
  const WindowedSmootherSummary& summary() const { return summary_; }

 private:
  struct Impl;
  bool InsertFrame(const OtsFrame& frame, const EkfState* initial_guess);
  std::unique_ptr<Impl> impl_;
  WindowedSmootherSummary summary_;
};

struct SmootherResult {
  std::vector<SmoothedState> states;
  WindowedSmootherSummary summary;
  // The same trajectory in the form of a filter's estimate (W_T_O = W_T_U U_T_O, velocity,
  // biases and pose covariance at every state time), so that EvaluateTracking, the CSV and TUM
  // writers and the plots take it as they take the EKF's. It has no NIS and no counters.
  TrackingEstimate estimate;
};

// Smooths a whole session (the session's filter setup: marker geometry, O_T_U, W_g, noise,
// latency). The states start from the tightly coupled EKF's estimate of the session: `start` when
// the caller has it already (it must be of this session with this setup), else it is computed.
// Throws std::invalid_argument for invalid options or a session whose filter never starts.
SmootherResult SmoothSession(const TrackingSession& session,
                             const WindowedSmootherOptions& options = {},
                             const TrackingEstimate* start = nullptr);

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_WINDOWED_SMOOTHER_H_
