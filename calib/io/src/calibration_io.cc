#include "mocomp/calib/io/calibration_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "mocomp/core/check.h"
#include "mocomp/io/yaml_reader.h"

namespace mocomp::calib {
namespace {

using io::EmitPose;
using io::EmitVector;

// Writes an emitted YAML document to path; throws when writing fails.
void WriteYamlFile(const std::string& path, const YAML::Emitter& e) {
  std::ofstream f(path);
  f << e.c_str() << "\n";
  MOCOMP_THROW_UNLESS(f.good(), path << ": writing failed");
}

constexpr double kDeg = 180.0 / M_PI;

// KEY: {translation_mm: [x, y, z], rotation_deg: [x, y, z]} of a pose's 1-sigma.
void EmitSigma(YAML::Emitter& e, const char* key, const Vector6d& s) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "translation_mm"
    << YAML::Value << YAML::Flow << std::vector<double>{1e3 * s[0], 1e3 * s[1], 1e3 * s[2]}
    << YAML::Key << "rotation_deg" << YAML::Value << YAML::Flow
    << std::vector<double>{kDeg * s[3], kDeg * s[4], kDeg * s[5]} << YAML::EndMap;
}

}  // namespace

void WriteCalibrationResult(const std::string& path, const RobotWorldHandEyeSummary& r) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "W_T_B" << YAML::Value;
  EmitPose(e, r.W_T_B);
  e << YAML::Key << "H_T_M" << YAML::Value;
  EmitPose(e, r.H_T_M);
  EmitSigma(e, "sigma_W_T_B", r.sigma_W_T_B);
  EmitSigma(e, "sigma_H_T_M", r.sigma_H_T_M);
  e << YAML::Key << "correlation_order" << YAML::Value
    << "W_T_B rotation xyz, W_T_B translation xyz, H_T_M rotation xyz, H_T_M translation xyz";
  e << YAML::Key << "correlation" << YAML::Value << YAML::BeginSeq;
  for (int a = 0; a < 12; ++a) {
    std::vector<double> row;
    for (int b = 0; b < 12; ++b) row.push_back(std::round(1e4 * r.correlation(a, b)) / 1e4);
    e << YAML::Flow << row;
  }
  e << YAML::EndSeq;
  if (r.dh_correction.size() > 0) {
    // The distributed error model: corrections of the session's DH parameters per joint.
    e << YAML::Key << "kinematic_corrections" << YAML::Value << YAML::BeginSeq;
    for (Eigen::Index i = 0; 4 * i + 3 < r.dh_correction.size(); ++i) {
      const auto c = r.dh_correction.segment<4>(4 * i),
                 sd = r.sigma_dh_correction.segment<4>(4 * i);
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << i + 1 << YAML::Key
        << "da_mm" << YAML::Value << 1e3 * c[0] << YAML::Key << "dalpha_deg" << YAML::Value
        << kDeg * c[1] << YAML::Key << "dd_mm" << YAML::Value << 1e3 * c[2] << YAML::Key
        << "dtheta_deg" << YAML::Value << kDeg * c[3] << YAML::Key << "sigma" << YAML::Value
        << YAML::Flow << std::vector<double>{1e3 * sd[0], kDeg * sd[1], 1e3 * sd[2], kDeg * sd[3]}
        << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "kinematic_held_fixed" << YAML::Value << YAML::Flow
      << r.fixed_kinematic_parameters;
  }
  e << YAML::Key << "residual_rms_mm" << YAML::Value << 1e3 * r.rms_residual_m;
  e << YAML::Key << "residual_max_mm" << YAML::Value << 1e3 * r.max_residual_m;
  // The factor on the session's marker noise that the residuals gave (robust scale).
  e << YAML::Key << "noise_scale" << YAML::Value << r.noise_scale;
  if (r.held_out.folds > 0) {
    // Measured markers predicted by a fit that did not see their samples (contiguous folds).
    e << YAML::Key << "held_out" << YAML::Value << YAML::BeginMap << YAML::Key << "folds"
      << YAML::Value << r.held_out.folds << YAML::Key << "markers" << YAML::Value
      << r.held_out.markers << YAML::Key << "rms_mm" << YAML::Value << 1e3 * r.held_out.rms_m
      << YAML::EndMap;
  }
  e << YAML::Key << "samples" << YAML::Value << YAML::BeginSeq;
  for (size_t i = 0; i < r.sample_rms_m.size(); ++i) {
    const bool outlier = std::find(r.outlier_samples.begin(), r.outlier_samples.end(),
                                   static_cast<int>(i)) != r.outlier_samples.end();
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "sample" << YAML::Value << i << YAML::Key
      << "rms_mm" << YAML::Value << 1e3 * r.sample_rms_m[i] << YAML::Key << "outlier" << YAML::Value
      << outlier << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "start" << YAML::Value << r.start << YAML::Key << "converged" << YAML::Value
    << r.converged << YAML::Key << "iterations" << YAML::Value << r.iterations;
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : r.warnings) e << w;
  e << YAML::EndSeq << YAML::EndMap;
  WriteYamlFile(path, e);
}

void WriteTargetCalibrationResult(const std::string& path, const TargetCalibrationSummary& r) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap << YAML::Key << "target"
    << YAML::Value << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : r.target.markers) EmitVector(e, m);
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "O_T_U" << YAML::Value;
  EmitPose(e, r.O_T_U);
  e << YAML::Key << "W_g" << YAML::Value;
  EmitVector(e, r.W_g);
  e << YAML::Key << "latency_s" << YAML::Value << r.latency_s;
  e << YAML::Key << "sigma_O_T_U" << YAML::Value << YAML::BeginMap << YAML::Key << "translation_mm"
    << YAML::Value << YAML::Flow
    << std::vector<double>{1e3 * r.sigma_O_T_U[0], 1e3 * r.sigma_O_T_U[1], 1e3 * r.sigma_O_T_U[2]}
    << YAML::Key << "rotation_deg" << YAML::Value << YAML::Flow
    << std::vector<double>{kDeg * r.sigma_O_T_U[3], kDeg * r.sigma_O_T_U[4],
                           kDeg * r.sigma_O_T_U[5]}
    << YAML::EndMap;
  e << YAML::Key << "sigma_markers_mm" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : r.sigma_markers_m) {
    e << YAML::Flow << std::vector<double>{1e3 * s.x(), 1e3 * s.y(), 1e3 * s.z()};
  }
  e << YAML::EndSeq;
  e << YAML::Key << "sigma_W_g" << YAML::Value << YAML::Flow
    << std::vector<double>{r.sigma_W_g.x(), r.sigma_W_g.y(), r.sigma_W_g.z()};
  e << YAML::Key << "sigma_latency_ms" << YAML::Value << 1e3 * r.sigma_latency_s;
  e << YAML::Key << "marker_rms_mm" << YAML::Value << 1e3 * r.marker_rms_m;
  e << YAML::Key << "markers_gated" << YAML::Value << r.markers_gated;
  e << YAML::Key << "converged" << YAML::Value << r.converged;
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : r.warnings) e << w;
  e << YAML::EndSeq << YAML::EndMap;
  WriteYamlFile(path, e);
}

void WritePosePairResult(const std::string& path, const PosePairSummary& r,
                         const TimeOffsetSummary* t, const PoseStreamsRead* streams) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "relation" << YAML::Value << "A_i X = Z B_i";
  e << YAML::Key << "X" << YAML::Value;
  EmitPose(e, r.X);
  e << YAML::Key << "Z" << YAML::Value;
  EmitPose(e, r.Z);
  EmitSigma(e, "sigma_X", r.sigma_X);
  EmitSigma(e, "sigma_Z", r.sigma_Z);
  // The least determined direction of each translation (a motion the poses lack).
  for (const auto& [key, obs] :
       {std::pair<const char*, const TranslationObservability*>{"X_translation", &r.X_translation},
        {"Z_translation", &r.Z_translation}}) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "weakest_direction"
      << YAML::Value << YAML::Flow
      << std::vector<double>{obs->weakest_direction.x(), obs->weakest_direction.y(),
                             obs->weakest_direction.z()}
      << YAML::Key << "weakest_sigma_mm" << YAML::Value << 1e3 * obs->weakest_sigma_m << YAML::Key
      << "across_sigma_mm" << YAML::Value << 1e3 * obs->across_sigma_m << YAML::EndMap;
  }
  e << YAML::Key << "condition_number" << YAML::Value << r.condition_number;
  // Pairs predicted by a fit that did not see them (k contiguous folds).
  e << YAML::Key << "held_out" << YAML::Value << YAML::BeginMap << YAML::Key << "folds"
    << YAML::Value << r.held_out.folds << YAML::Key << "rms_mm" << YAML::Value
    << 1e3 * r.held_out.rms_translation_m << YAML::Key << "rms_deg" << YAML::Value
    << kDeg * r.held_out.rms_rotation_rad << YAML::EndMap;
  e << YAML::Key << "residual_rms_mm" << YAML::Value << 1e3 * r.rms_translation_m;
  e << YAML::Key << "residual_rms_deg" << YAML::Value << kDeg * r.rms_rotation_rad;
  e << YAML::Key << "pairs" << YAML::Value << r.pair_translation_m.size();
  e << YAML::Key << "outlier_pairs" << YAML::Value << YAML::Flow << r.outliers;
  // Each outlier's whitened residual norm: how far it stands out, at the scale below.
  std::vector<double> normalised;
  for (int i : r.outliers) normalised.push_back(r.pair_normalised[i]);
  e << YAML::Key << "outlier_normalised_residuals" << YAML::Value << YAML::Flow << normalised;
  e << YAML::Key << "pair_sigma_mm" << YAML::Value << 1e3 * r.sigma_m;
  e << YAML::Key << "pair_sigma_deg" << YAML::Value << kDeg * r.sigma_rad;
  e << YAML::Key << "scale_iterations" << YAML::Value << r.scale_iterations;
  // How well the poses excite rotation: X and Z are observable only through it.
  for (const auto& [key, spread] :
       {std::pair<const char*, const RotationSpread*>{"a_rotations", &r.a_spread},
        {"b_rotations", &r.b_spread}}) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "max_relative_deg" << YAML::Value << kDeg * spread->max_angle_rad;
    e << YAML::Key << "median_relative_deg" << YAML::Value << kDeg * spread->median_angle_rad;
    e << YAML::Key << "weakest_axis" << YAML::Value;
    EmitVector(e, spread->weakest_axis);
    e << YAML::Key << "weakest_rms_deg" << YAML::Value
      << kDeg * std::sqrt(std::max(0.0, spread->axis_excitation[0]));
    e << YAML::Key << "strongest_rms_deg" << YAML::Value
      << kDeg * std::sqrt(std::max(0.0, spread->axis_excitation[2]));
    e << YAML::EndMap;
  }
  e << YAML::Key << "warnings" << YAML::Value << r.warnings;
  if (t) {
    e << YAML::Key << "time_offset_s" << YAML::Value << t->offset_s;
    e << YAML::Key << "sigma_time_offset_s" << YAML::Value << t->sigma_offset_s;
    // The same over disjoint time windows (consecutive pairs are not independent).
    e << YAML::Key << "sigma_time_offset_windows_s" << YAML::Value << t->sigma_offset_windows_s;
    e << YAML::Key << "window_time_offsets_s" << YAML::Value << YAML::Flow << t->window_offsets_s;
    if (!t->bootstrap_offsets_s.empty()) {
      e << YAML::Key << "sigma_time_offset_bootstrap_s" << YAML::Value
        << t->sigma_offset_bootstrap_s;
      e << YAML::Key << "bootstrap_replicates" << YAML::Value
        << static_cast<int>(t->bootstrap_offsets_s.size());
    }
    e << YAML::Key << "time_offset_from_speeds_s" << YAML::Value << t->correlation_offset_s;
  }
  if (streams) {
    e << YAML::Key << "streams" << YAML::Value << YAML::BeginMap << YAML::Key << "a_poses"
      << YAML::Value << streams->a_poses << YAML::Key << "b_poses" << YAML::Value
      << streams->b_poses << YAML::Key << "a_repeated_stamps_merged" << YAML::Value
      << streams->a_repeated_stamps_merged << YAML::Key << "b_repeated_stamps_merged" << YAML::Value
      << streams->b_repeated_stamps_merged << YAML::EndMap;
  }
  e << YAML::Key << "start" << YAML::Value << r.start << YAML::Key << "converged" << YAML::Value
    << r.converged << YAML::EndMap;
  WriteYamlFile(path, e);
}

}  // namespace mocomp::calib
