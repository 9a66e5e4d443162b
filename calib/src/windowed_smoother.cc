#include "mocomp/calib/windowed_smoother.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>

#include <ceres/ceres.h>
#include <Eigen/Eigenvalues>

#include "chain_covariance.h"
#include "mocomp/calib/imu_preintegration.h"
#include "mocomp/calib/smoother_factors.h"
#include "mocomp/core/check.h"
#include "mocomp/core/marker_noise_model.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/se3.h"
#include "mocomp/offline/tracking_replay.h"
#include "state_normal_equations.h"

namespace mocomp::calib {

bool WindowedSmootherOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(window_s > 0.0)) return fail("window_s must be positive (infinite for a batch)");
  if (!(solve_every_s >= 0.0)) return fail("solve_every_s must be >= 0");
  if (!(huber_sigma > 0.0 && gate_chi2 > 0.0))
    return fail("huber_sigma and gate_chi2 must be positive");
  if (!(function_tolerance > 0.0)) return fail("function_tolerance must be positive");
  if (max_iterations < 1 || max_iterations_per_step < 1 || num_threads < 1) {
    return fail("max_iterations, max_iterations_per_step and num_threads must be >= 1");
  }
  return true;
}

std::string WindowedSmootherSummary::BriefReport() const {
  std::ostringstream s;
  s << states << " states, " << markers_used << " markers (" << markers_gated << " gated), "
    << marginalized << " marginalised, " << solves << " solves (" << iterations << " iterations, "
    << failed_solves << " failed), " << solve_time_s << " s in Ceres (max " << max_solve_time_s
    << " s per solve), " << frames_skipped << " frames and " << imu_rejected
    << " IMU samples skipped";
  return s.str();
}

namespace {

struct State {
  double t_s = 0.0;
  SmootherStateBlocks blocks;
  std::vector<ceres::ResidualBlockId> markers;
  ceres::ResidualBlockId prior = nullptr;
  ceres::ResidualBlockId imu_to_next = nullptr, walk_to_next = nullptr;
  int markers_used = 0;
};

}  // namespace

struct WindowedSmoother::Impl {
  Impl(const OtsImuEkfOptions& f, const WindowedSmootherOptions& o)
      : filter(f), options(o), noise(f.ots.noise_lateral_m, f.ots.noise_along_m, f.ots.W_cameras) {
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.enable_fast_removal = true;
    problem = std::make_unique<ceres::Problem>(po);
    huber = std::make_unique<ceres::HuberLoss>(o.huber_sigma);
    const Pose U_T_O = Inverse(f.O_T_U);
    for (const auto& m : f.target.markers) U_markers.push_back(U_T_O * m);
  }

  void AddBlocks(State* s) {
    problem->AddParameterBlock(s->blocks.pose, 7, &pose_manifold);
    problem->AddParameterBlock(s->blocks.velocity, 3);
    problem->AddParameterBlock(s->blocks.bias, 6);
  }

  // A prior on the first state: the filter's initial standard deviations.
  void AddInitialPrior(State* s) {
    const Matrix15d A = filter.InitialSigmas().cwiseInverse().asDiagonal();
    s->prior =
        problem->AddResidualBlock(MakeStatePrior(A, Vector15d::Zero(), s->blocks.Get()), nullptr,
                                  s->blocks.pose, s->blocks.velocity, s->blocks.bias);
  }

  // The oldest state leaves: its information moves into a prior on the next one.
  void MarginalizeOldest(WindowedSmootherSummary* summary) {
    State& s0 = *states.front();
    State& s1 = *states[1];
    if (options.marginalize) {
      Matrix30d H = Matrix30d::Zero();
      Vector30d g = Vector30d::Zero();
      for (auto id : s0.markers) AddNormalEquations(*problem, id, s0.blocks, &s1.blocks, &H, &g);
      for (auto id : {s0.prior, s0.imu_to_next, s0.walk_to_next}) {
        if (id) AddNormalEquations(*problem, id, s0.blocks, &s1.blocks, &H, &g);
      }
      const Matrix15d Hmm =
          0.5 * (H.topLeftCorner<15, 15>() + H.topLeftCorner<15, 15>().transpose());
      const Eigen::LDLT<Matrix15d> ldlt(Hmm + 1e-12 * Matrix15d::Identity());
      const Matrix15d Hs = H.bottomRightCorner<15, 15>() -
                           H.bottomLeftCorner<15, 15>() * ldlt.solve(H.topRightCorner<15, 15>());
      const Vector15d gs = g.tail<15>() - H.bottomLeftCorner<15, 15>() * ldlt.solve(g.head<15>());
      const Eigen::SelfAdjointEigenSolver<Matrix15d> eig(0.5 * (Hs + Hs.transpose()));
      const Vector15d lambda = eig.eigenvalues();
      const double floor = 1e-12 * std::max(lambda.maxCoeff(), 1e-300);
      Vector15d sq = Vector15d::Zero(), inv_sq = Vector15d::Zero();
      for (int k = 0; k < 15; ++k) {
        if (lambda[k] > floor) {
          sq[k] = std::sqrt(lambda[k]);
          inv_sq[k] = 1.0 / sq[k];
        }
      }
      const Matrix15d A = sq.asDiagonal() * eig.eigenvectors().transpose();
      const Vector15d c = inv_sq.asDiagonal() * (eig.eigenvectors().transpose() * gs);
      if (s1.prior) problem->RemoveResidualBlock(s1.prior);
      s1.prior = problem->AddResidualBlock(MakeStatePrior(A, c, s1.blocks.Get()), nullptr,
                                           s1.blocks.pose, s1.blocks.velocity, s1.blocks.bias);
    }
    problem->RemoveParameterBlock(s0.blocks.pose);  // and every residual block on it
    problem->RemoveParameterBlock(s0.blocks.velocity);
    problem->RemoveParameterBlock(s0.blocks.bias);
    states.pop_front();
    ++summary->marginalized;
  }

  bool SolveOnce(int max_iterations, WindowedSmootherSummary* summary) {
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.max_num_iterations = max_iterations;
    so.num_threads = options.num_threads;
    so.function_tolerance = options.function_tolerance;
    so.logging_type = ceres::SILENT;
    // The states start from the EKF's estimate or the IMU's prediction, near the optimum: start
    // with Gauss-Newton-sized steps (Ceres's default radius, 1e4, took 11 iterations on the
    // 30 s batch where 4 suffice; a step that fails still shrinks the region).
    so.initial_trust_region_radius = 1e8;
    ceres::Solver::Summary s;
    const auto t0 = std::chrono::steady_clock::now();
    ceres::Solve(so, problem.get(), &s);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++summary->solves;
    summary->iterations += static_cast<int64_t>(s.iterations.size());
    summary->solve_time_s += dt;
    summary->max_solve_time_s = std::max(summary->max_solve_time_s, dt);
    summary->final_cost = s.final_cost;
    if (!s.IsSolutionUsable()) ++summary->failed_solves;
    return s.IsSolutionUsable();
  }

  // Removes markers whose whitened residual is beyond the gate; true when any was removed.
  bool GateMarkers(WindowedSmootherSummary* summary) {
    bool removed = false;
    for (auto& s : states) {
      for (auto it = s->markers.begin(); it != s->markers.end();) {
        double cost = 0.0;
        problem->EvaluateResidualBlock(*it, false, &cost, nullptr, nullptr);
        if (2.0 * cost > options.gate_chi2) {
          problem->RemoveResidualBlock(*it);
          it = s->markers.erase(it);
          --s->markers_used;
          --summary->markers_used;
          ++summary->markers_gated;
          removed = true;
        } else {
          ++it;
        }
      }
    }
    return removed;
  }

  // The batch (and the final solve) solves again without the gated markers.
  void Solve(int max_iterations, WindowedSmootherSummary* summary) {
    if (states.empty()) return;
    if (SolveOnce(max_iterations, summary) && GateMarkers(summary)) {
      SolveOnce(max_iterations, summary);
    }
  }

  // A step of the window: a bounded solve. It does not solve again after the gate: the next
  // step's solve is that re-solve, and a state leaves the window only after tens of them, so
  // solving twice at one step only doubled the worst step's cost.
  void SolveStep(WindowedSmootherSummary* summary) {
    if (!states.empty() && SolveOnce(options.max_iterations_per_step, summary)) {
      GateMarkers(summary);
    }
  }

  // Marginal covariances of the poses of the first `count` states in the window. The states
  // form a chain (each residual touches one state or two neighbours), so the information matrix
  // is block tridiagonal, and its inverse's diagonal blocks are exact in O(N)
  // (chain_covariance.h).
  std::vector<Matrix6d> PoseCovariances(size_t count) const {
    const size_t n = states.size();
    std::vector<Matrix15d> D(n, Matrix15d::Zero()), B(n, Matrix15d::Zero());
    for (size_t k = 0; k < n; ++k) {
      const State& s = *states[k];
      const State* next = k + 1 < n ? states[k + 1].get() : nullptr;
      Matrix30d H = Matrix30d::Zero();
      Vector30d g = Vector30d::Zero();
      const SmootherStateBlocks* b = next ? &next->blocks : nullptr;
      for (auto id : s.markers) AddNormalEquations(*problem, id, s.blocks, b, &H, &g);
      if (s.prior) AddNormalEquations(*problem, s.prior, s.blocks, b, &H, &g);
      for (auto id : {s.imu_to_next, s.walk_to_next}) {
        if (id && next) AddNormalEquations(*problem, id, s.blocks, b, &H, &g);
      }
      D[k] += H.topLeftCorner<15, 15>();
      if (next) {
        D[k + 1] += H.bottomRightCorner<15, 15>();
        B[k] = H.topRightCorner<15, 15>();
      }
    }
    std::vector<Matrix6d> out;
    for (const Matrix15d& S : ChainMarginalCovariances(std::move(D), B, count)) {
      out.push_back(S.topLeftCorner<6, 6>());
    }
    return out;
  }

  SmoothedState Output(const State& s) const {
    SmoothedState o;
    o.t_s = s.t_s;
    o.x = s.blocks.Get();
    o.markers_used = s.markers_used;
    return o;
  }

  OtsImuEkfOptions filter;
  WindowedSmootherOptions options;
  MarkerNoiseModel noise;
  std::vector<Eigen::Vector3d> U_markers;
  PoseManifold pose_manifold;
  std::unique_ptr<ceres::HuberLoss> huber;
  std::unique_ptr<ceres::Problem> problem;
  std::deque<std::unique_ptr<State>> states;
  std::vector<ImuSample> imu;
  std::vector<SmoothedState> finished;
  struct Pending {
    OtsFrame frame;
    bool has_guess = false;
    EkfState guess;
  };
  static constexpr size_t kMaxPending = 16;
  std::deque<Pending> pending;
  double last_solve_t = -std::numeric_limits<double>::infinity();
};

WindowedSmoother::WindowedSmoother(const OtsImuEkfOptions& filter,
                                   const WindowedSmootherOptions& options) {
  ThrowUnlessValid(filter, "OtsImuEkfOptions");
  ThrowUnlessValid(options, "WindowedSmootherOptions");
  impl_ = std::make_unique<Impl>(filter, options);
}

WindowedSmoother::~WindowedSmoother() = default;

bool WindowedSmoother::AddImu(const ImuSample& sample) {
  Impl& m = *impl_;
  if (!(std::isfinite(sample.t_s) && sample.U_w.allFinite() && sample.U_a.allFinite()) ||
      (!m.imu.empty() && !(sample.t_s > m.imu.back().t_s))) {
    ++summary_.imu_rejected;
    return false;
  }
  m.imu.push_back(sample);
  // Frames that waited for the IMU to reach their physical time.
  while (!m.pending.empty() &&
         m.filter.ots.CaptureTime(m.pending.front().frame.t_rx_s) <= sample.t_s) {
    const Impl::Pending p = m.pending.front();
    m.pending.pop_front();
    InsertFrame(p.frame, p.has_guess ? &p.guess : nullptr);
  }
  return true;
}

bool WindowedSmoother::AddFrame(const OtsFrame& frame, const EkfState* initial_guess) {
  Impl& m = *impl_;
  const double t = m.filter.ots.CaptureTime(frame.t_rx_s);
  if (std::isfinite(t) && !m.imu.empty() && m.imu.back().t_s < t) {
    // The IMU has not reached the frame's physical time yet (a latency shorter than the IMU
    // period): wait for it, a bounded number of frames.
    if (m.pending.size() >= Impl::kMaxPending) {
      ++summary_.frames_skipped;
      return false;
    }
    m.pending.push_back(
        {frame, initial_guess != nullptr, initial_guess ? *initial_guess : EkfState()});
    return true;
  }
  return InsertFrame(frame, initial_guess);
}

bool WindowedSmoother::InsertFrame(const OtsFrame& frame, const EkfState* initial_guess) {
  Impl& m = *impl_;
  const double t = m.filter.ots.CaptureTime(frame.t_rx_s);
  const bool have_prev = !m.states.empty();
  const double t_prev = have_prev ? m.states.back()->t_s : -std::numeric_limits<double>::infinity();
  int usable = 0;
  for (int k = 0; k < frame.num_markers; ++k) {
    usable += IsUsableMarker(frame.markers[k], static_cast<int>(m.U_markers.size()),
                             m.filter.ots.quality_min);
  }
  if (!std::isfinite(t) || usable == 0 || !(t > t_prev + 1e-6) || m.imu.empty() ||
      m.imu.back().t_s < t || m.imu.front().t_s > t) {
    ++summary_.frames_skipped;
    return false;
  }
  auto s = std::make_unique<State>();
  s->t_s = t;
  const EkfState prev = have_prev ? m.states.back()->blocks.Get() : EkfState();
  ImuPreintegration pre(m.filter.imu.gyro_noise_density, m.filter.imu.accel_noise_density,
                        prev.U_b_a, prev.U_b_w);
  if (have_prev && !PreintegrateBetween(m.imu, t_prev, t, &pre)) {
    ++summary_.frames_skipped;
    return false;
  }
  if (initial_guess) {
    s->blocks.Set(*initial_guess);
  } else if (have_prev) {
    s->blocks.Set(pre.Predict(prev, m.filter.W_g));
  } else {
    const PointSetFitResult fit = FitPointSet(m.filter.target, frame.markers.data(),
                                              frame.num_markers, m.filter.ots.quality_min);
    if (!fit.ok) {
      ++summary_.frames_skipped;
      return false;
    }
    EkfState x;
    SetImuPose(fit.W_T_body * m.filter.O_T_U, &x);
    s->blocks.Set(x);
  }
  m.AddBlocks(s.get());
  for (int k = 0; k < frame.num_markers; ++k) {
    const MarkerObservation& o = frame.markers[k];
    if (!IsUsableMarker(o, static_cast<int>(m.U_markers.size()), m.filter.ots.quality_min))
      continue;
    s->markers.push_back(m.problem->AddResidualBlock(
        MakeMarkerFactor(m.U_markers[o.marker], o.W_p, m.noise.Covariance(o.W_p)), m.huber.get(),
        s->blocks.pose));
    ++s->markers_used;
    ++summary_.markers_used;
  }
  if (have_prev) {
    State& p = *m.states.back();
    p.imu_to_next = m.problem->AddResidualBlock(MakeImuFactor(pre, m.filter.W_g), nullptr,
                                                p.blocks.pose, p.blocks.velocity, p.blocks.bias,
                                                s->blocks.pose, s->blocks.velocity);
    p.walk_to_next = m.problem->AddResidualBlock(
        MakeBiasWalkFactor(std::max(m.filter.imu.accel_bias_walk, 1e-9),
                           std::max(m.filter.imu.gyro_bias_walk, 1e-9), t - t_prev),
        nullptr, p.blocks.bias, s->blocks.bias);
  } else {
    m.AddInitialPrior(s.get());
  }
  m.states.push_back(std::move(s));
  ++summary_.states;
  // Only the samples after the newest state are needed from now on.
  auto first_needed = std::upper_bound(m.imu.begin(), m.imu.end(), t,
                                       [](double tt, const ImuSample& x) { return tt < x.t_s; });
  if (first_needed != m.imu.begin()) m.imu.erase(m.imu.begin(), first_needed - 1);

  if (!m.options.batch()) {
    size_t leaving = 0;
    while (leaving + 1 < m.states.size() && m.states[leaving]->t_s < t - m.options.window_s) {
      ++leaving;
    }
    // The covariances of all states that leave now from one pass over the window (after a gap
    // in the frames several leave at once: one pass each made that step's cost quadratic).
    // Marginalising the first before the second's is the same Schur complement.
    std::vector<Matrix6d> P;
    if (m.options.compute_covariance && leaving > 0) P = m.PoseCovariances(leaving);
    for (size_t k = 0; k < leaving; ++k) {
      SmoothedState out = m.Output(*m.states.front());
      if (!P.empty()) out.P_pose = P[k];
      m.finished.push_back(out);
      m.MarginalizeOldest(&summary_);
    }
    if (t - m.last_solve_t >= m.options.solve_every_s) {
      m.SolveStep(&summary_);
      m.last_solve_t = t;
    }
  }
  return true;
}

void WindowedSmoother::Solve() { impl_->Solve(impl_->options.max_iterations, &summary_); }

std::vector<SmoothedState> WindowedSmoother::WindowStates() const {
  std::vector<SmoothedState> out;
  for (const auto& s : impl_->states) out.push_back(impl_->Output(*s));
  return out;
}

std::vector<SmoothedState> WindowedSmoother::Finish() {
  Impl& m = *impl_;
  summary_.frames_skipped += static_cast<int64_t>(m.pending.size());  // the IMU never got there
  m.pending.clear();
  m.Solve(m.options.max_iterations, &summary_);
  std::vector<SmoothedState> out = m.finished;
  std::vector<Matrix6d> P;
  if (m.options.compute_covariance && !m.states.empty()) P = m.PoseCovariances(m.states.size());
  for (size_t k = 0; k < m.states.size(); ++k) {
    out.push_back(m.Output(*m.states[k]));
    if (!P.empty()) out.back().P_pose = P[k];
  }
  return out;
}

namespace {

// The EKF's estimate at t (interpolated between its IMU-rate outputs), as an initial guess.
bool EkfGuessAt(const TrackingEstimate& est, const Pose& O_T_U, double t, EkfState* x) {
  if (est.t_s.empty() || t < est.t_s.front() || t > est.t_s.back()) return false;
  size_t k =
      static_cast<size_t>(std::upper_bound(est.t_s.begin(), est.t_s.end(), t) - est.t_s.begin());
  k = std::min(std::max<size_t>(k, 1), est.t_s.size() - 1);
  const double dt = est.t_s[k] - est.t_s[k - 1];
  const double s = dt > 0.0 ? std::clamp((t - est.t_s[k - 1]) / dt, 0.0, 1.0) : 1.0;
  SetImuPose(Interpolate(est.W_T_O[k - 1], est.W_T_O[k], s) * O_T_U, x);
  x->W_v_U = est.W_v_U[k - 1] + s * (est.W_v_U[k] - est.W_v_U[k - 1]);
  x->U_b_a = est.U_b_a[k];
  x->U_b_w = est.U_b_w[k];
  return true;
}

}  // namespace

SmootherResult SmoothSession(const TrackingSession& session, const WindowedSmootherOptions& options,
                             const TrackingEstimate* start) {
  WindowedSmoother smoother(session.filter, options);
  const TrackingEstimate own =
      start ? TrackingEstimate{} : ReplayTracking(session, TrackingMode::kTight);
  const TrackingEstimate& ekf = start ? *start : own;
  MOCOMP_THROW_UNLESS(!ekf.t_s.empty(),
                      "the session's filter never starts (no frame with 3 or "
                      "more usable target markers)");
  size_t i = 0, j = 0;
  while (i < session.imu.size() || j < session.ots.size()) {
    const bool take_imu = j >= session.ots.size() ||
                          (i < session.imu.size() && session.imu[i].t_s <= session.ots[j].t_rx_s);
    if (take_imu) {
      smoother.AddImu(session.imu[i++]);
      continue;
    }
    const OtsFrame& f = session.ots[j++];
    EkfState guess;
    const bool have_guess =
        EkfGuessAt(ekf, session.filter.O_T_U, session.filter.ots.CaptureTime(f.t_rx_s), &guess);
    smoother.AddFrame(f, have_guess ? &guess : nullptr);
  }
  SmootherResult r;
  r.states = smoother.Finish();
  r.summary = smoother.summary();
  const Pose U_T_O = Inverse(session.filter.O_T_U);
  TrackingEstimate& e = r.estimate;
  for (const SmoothedState& s : r.states) {
    e.t_s.push_back(s.t_s);
    e.W_T_O.push_back(ImuPose(s.x) * U_T_O);
    e.W_v_U.push_back(s.x.W_v_U);
    e.U_b_a.push_back(s.x.U_b_a);
    e.U_b_w.push_back(s.x.U_b_w);
    if (options.compute_covariance) e.P_pose.push_back(s.P_pose);
  }
  return r;
}

}  // namespace mocomp::calib
