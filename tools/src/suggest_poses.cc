#include "suggest_poses.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>

#include "mocomp/calib/pose_suggestion.h"
#include "mocomp/core/check.h"
#include "mocomp/core/serial_chain.h"
#include "mocomp/io/calibration_session_io.h"

namespace mocomp::tools {
namespace {
constexpr double kDeg = 180.0 / M_PI;
}  // namespace

void SuggestNextPoses(const CalibrationSession& p, const calib::RobotWorldHandEyeSummary& s,
                      const SuggestArgs& a, std::ostream& out) {
  const int n = static_cast<int>(p.chain.size());
  std::vector<JointVector> candidates;
  std::string from;
  if (!a.candidates.empty()) {
    candidates = io::ReadJointConfigurations(a.candidates, n);
    from = a.candidates;
  } else {
    const SerialChain arm(p.chain);
    JointVector lo = arm.q_min(), hi = arm.q_max();
    if (a.range == "session") {
      lo = JointVector::Constant(n, 1e9);
      hi = -lo;
      for (const CalibrationSample& x : p.samples) {
        lo = lo.cwiseMin(x.q);
        hi = hi.cwiseMax(x.q);
      }
      lo.array() -= a.margin_rad;
      hi.array() += a.margin_rad;
    }
    std::unique_ptr<Eigen::AlignedBox3d> box;
    if (!a.workspace.empty()) {
      box = std::make_unique<Eigen::AlignedBox3d>(
          Eigen::Vector3d(a.workspace[0], a.workspace[1], a.workspace[2]),
          Eigen::Vector3d(a.workspace[3], a.workspace[4], a.workspace[5]));
    }
    candidates = calib::SampleCandidateConfigurations(p.chain, lo, hi, a.sample, 1, box.get());
    from = std::to_string(candidates.size()) + " sampled in " +
           (a.range == "session" ? "the session's joint range" : "the joint limits") +
           (box ? " and the workspace box" : "");
    MOCOMP_THROW_UNLESS(!candidates.empty(),
                        "calibrate --suggest: no configuration of the joint range has its hand "
                        "in the --workspace box");
  }
  calib::PoseSuggestionOptions o;
  o.count = a.count;
  CalibrationSession scaled = p;  // the sigmas in the noise the data gave
  scaled.ots.noise_lateral_m *= s.noise_scale;
  scaled.ots.noise_along_m *= s.noise_scale;
  const calib::PoseSuggestionSummary sug =
      calib::SuggestPoses(scaled, s.W_T_B, s.H_T_M, candidates, o);
  const auto worst = [](const Vector6d& b, const Vector6d& m, int k) {
    return std::max(b.segment<3>(k).maxCoeff(), m.segment<3>(k).maxCoeff());
  };
  out << std::setprecision(3) << "\n  next poses (D-optimal, candidates: " << from
      << "); largest sigma of W_T_B and H_T_M now "
      << 1e3 * worst(sug.sigma_W_T_B, sug.sigma_H_T_M, 0) << " mm, "
      << kDeg * worst(sug.sigma_W_T_B, sug.sigma_H_T_M, 3) << " deg:\n"
      << "    rank candidate  gain (nats)  sigma after (mm, deg)  q (deg)\n";
  std::vector<JointVector> chosen;
  for (size_t k = 0; k < sug.suggestions.size(); ++k) {
    const calib::PoseSuggestion& x = sug.suggestions[k];
    out << "    " << std::setw(4) << k + 1 << std::setw(10) << x.candidate << std::setw(13)
        << x.information_gain_nats << std::setw(11) << 1e3 * worst(x.sigma_W_T_B, x.sigma_H_T_M, 0)
        << std::setw(11) << kDeg * worst(x.sigma_W_T_B, x.sigma_H_T_M, 3) << "  ";
    for (int i = 0; i < x.q.size(); ++i)
      out << (i ? " " : "") << std::setprecision(1) << kDeg * x.q[i];
    out << std::setprecision(3) << "\n";
    chosen.push_back(x.q);
  }
  if (!a.out.empty()) {
    io::WriteJointConfigurations(a.out, chosen);
    out << "  wrote " << a.out << " (the suggestions in samples.csv's format)\n";
  }
}

}  // namespace mocomp::tools
