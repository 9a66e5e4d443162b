#include "mocomp/io/estimate_writer.h"

#include <cmath>
#include <utility>
#include <vector>

#include "mocomp/core/check.h"
#include "mocomp/io/session_io.h"
#include "tum_rows.h"

namespace mocomp::io {
namespace {

// The CSV's columns: the pose always, the states and the standard deviations when the estimate
// has them.
struct EstimateColumns {
  bool states = false;
  bool sigmas = false;
};

EstimateColumns ColumnsOf(const TrackingEstimate& est) {
  return {!est.W_v_U.empty(), !est.P_pose.empty()};
}

std::vector<std::string> EstimateHeader(EstimateColumns c) {
  std::vector<std::string> header{"t_s", "x_m", "y_m", "z_m", "qx", "qy", "qz", "qw"};
  if (c.states) {
    for (const char* h : {"vx_mps", "vy_mps", "vz_mps", "bax_mps2", "bay_mps2", "baz_mps2",
                          "bwx_radps", "bwy_radps", "bwz_radps"}) {
      header.push_back(h);
    }
  }
  if (c.sigmas) {
    for (const char* h : {"sigma_x_mm", "sigma_y_mm", "sigma_z_mm", "sigma_rx_deg", "sigma_ry_deg",
                          "sigma_rz_deg"}) {
      header.push_back(h);
    }
  }
  return header;
}

void WriteEstimateRows(CsvWriter& csv, const TrackingEstimate& est, EstimateColumns c) {
  constexpr double kDeg = 180.0 / M_PI;
  std::vector<double> row;
  for (size_t i = 0; i < est.t_s.size(); ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(est.W_T_O[i].linear()).normalized();
    const Eigen::Vector3d& p = est.W_T_O[i].translation();
    row.assign({est.t_s[i], p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
    if (c.states) {
      for (const Eigen::Vector3d* v : {&est.W_v_U[i], &est.U_b_a[i], &est.U_b_w[i]}) {
        row.insert(row.end(), {v->x(), v->y(), v->z()});
      }
    }
    if (c.sigmas) {
      for (int k = 0; k < 3; ++k) row.push_back(1e3 * std::sqrt(est.P_pose[i](k, k)));
      for (int k = 3; k < 6; ++k) row.push_back(kDeg * std::sqrt(est.P_pose[i](k, k)));
    }
    csv.Row(row);
  }
}

std::string FilterFileStem(const std::string& csv_path) {
  const bool csv = csv_path.size() > 4 && csv_path.compare(csv_path.size() - 4, 4, ".csv") == 0;
  return csv_path.substr(0, csv_path.size() - (csv ? 4 : 0));
}

const std::vector<std::string> kNisHeader{"t_s", "nis", "dof"};

void WriteNisRows(CsvWriter& csv, const std::vector<NisSample>& nis) {
  for (const NisSample& s : nis) csv.Row({s.t_s, s.nis, static_cast<double>(s.dof)});
}

void WriteCountersCsv(const std::string& path, const OtsImuEkfCounters& c) {
  CsvWriter counters(
      path, {"imu_samples", "imu_rejected", "frames_fused", "frames_too_old", "frames_out_of_order",
             "frames_pending_dropped", "frames_without_markers", "markers_used", "markers_dropped",
             "markers_gated", "reacquisitions", "frames_inflated"});
  counters.Row({static_cast<double>(c.imu_samples), static_cast<double>(c.imu_rejected),
                static_cast<double>(c.frames_fused), static_cast<double>(c.frames_too_old),
                static_cast<double>(c.frames_out_of_order),
                static_cast<double>(c.frames_pending_dropped),
                static_cast<double>(c.frames_without_markers), static_cast<double>(c.markers_used),
                static_cast<double>(c.markers_dropped), static_cast<double>(c.markers_gated),
                static_cast<double>(c.reacquisitions), static_cast<double>(c.frames_inflated)});
  counters.Close();
}

}  // namespace

void WriteEstimateCsv(const std::string& path, const TrackingEstimate& est,
                      bool with_filter_files) {
  const EstimateColumns columns = ColumnsOf(est);
  CsvWriter csv(path, EstimateHeader(columns));
  WriteEstimateRows(csv, est, columns);
  csv.Close();
  if (!with_filter_files) return;
  const std::string stem = FilterFileStem(path);
  CsvWriter nis(stem + "_nis.csv", kNisHeader);
  WriteNisRows(nis, est.nis);
  nis.Close();
  WriteCountersCsv(stem + "_counters.csv", est.counters);
}

void WriteEstimate(const std::string& tum_path, const std::string& csv_path,
                   const TrackingEstimate& est, bool with_filter_files) {
  std::future<void> tum =
      std::async(std::launch::async, [&] { WriteTum(tum_path, est.t_s, est.W_T_O); });
  try {
    WriteEstimateCsv(csv_path, est, with_filter_files);
  } catch (...) {
    tum.wait();
    throw;
  }
  tum.get();
}

EstimateWriter::EstimateWriter(const std::string& tum_path, const std::string& csv_path,
                               TrackingMode mode)
    : csv_path_(csv_path),
      states_(mode != TrackingMode::kOtsOnly),
      tum_(tum_path),
      csv_(csv_path, EstimateHeader({states_, states_})),
      nis_(FilterFileStem(csv_path) + "_nis.csv", kNisHeader) {
  tum_.Text(kTumHeader);
}

EstimateWriter::~EstimateWriter() {
  if (pending_.valid()) pending_.wait();
}

void EstimateWriter::Wait() {
  if (pending_.valid()) pending_.get();
}

void EstimateWriter::Append(TrackingEstimate&& piece) {
  const size_t rows = states_ ? piece.t_s.size() : 0;
  MOCOMP_THROW_UNLESS(piece.W_T_O.size() == piece.t_s.size() && piece.W_v_U.size() == rows &&
                          piece.U_b_a.size() == rows && piece.U_b_w.size() == rows &&
                          piece.P_pose.size() == rows,
                      csv_path_ << ": a piece without the columns of its mode's estimate");
  Wait();
  writing_ = std::move(piece);
  pending_ = std::async(std::launch::async, [this] { Write(writing_); });
}

void EstimateWriter::Write(const TrackingEstimate& piece) {
  WriteTumRows(tum_, piece.t_s, piece.W_T_O);
  WriteEstimateRows(csv_, piece, {states_, states_});
  WriteNisRows(nis_, piece.nis);
}

void EstimateWriter::Close(const OtsImuEkfCounters& counters) {
  Wait();
  tum_.Close();
  csv_.Close();
  nis_.Close();
  WriteCountersCsv(FilterFileStem(csv_path_) + "_counters.csv", counters);
}

EstimateFilesSummary WriteEstimateFiles(TrackingMode mode, const std::string& tum_path,
                                        const std::string& csv_path,
                                        const EstimatePieceSource& replay) {
  // A piece of 16384 rows (33 s at 500 Hz, 8 MB with the covariances) keeps both threads busy.
  constexpr size_t kPieceRows = 1 << 14;
  EstimateFilesSummary summary;
  std::optional<EstimateWriter> writer;  // opened at the first row: no files when nothing starts
  summary.counters = replay(kPieceRows, [&](TrackingEstimate& piece) {
    if (!writer) {
      writer.emplace(tum_path, csv_path, mode);
      summary.t_first_s = piece.t_s.front();
    }
    summary.rows += piece.t_s.size();
    summary.t_last_s = piece.t_s.back();
    writer->Append(std::move(piece));
  });
  if (writer) writer->Close(summary.counters);
  return summary;
}

}  // namespace mocomp::io
