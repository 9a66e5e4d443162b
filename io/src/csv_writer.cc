#include "mocomp/io/csv_writer.h"

#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp::io {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> header)
    : path_(path), columns_(header.size()), out_(path) {
  for (size_t i = 0; i < header.size(); ++i) out_.Text(i ? "," : "").Text(header[i]);
  out_.Text("\n");
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Row(const std::vector<double>& values) {
  MOCOMP_THROW_UNLESS(values.size() == columns_, path_ << ": " << columns_ << " values expected, "
                                                       << values.size() << " given");
  for (size_t i = 0; i < values.size(); ++i) out_.Text(i ? "," : "").General(values[i], 10);
  out_.Text("\n");
}

void CsvWriter::Close() { out_.Close(); }

void WriteTaskSpaceRunCsv(const std::string& path, const sim::TaskSpaceRun& run) {
  constexpr double kDeg = 180.0 / M_PI;
  CsvWriter csv(path, {"t_s", "des_x_m", "des_y_m", "des_z_m", "true_x_m", "true_y_m",
                       "true_z_m", "err_x_mm", "err_y_mm", "err_z_mm", "err_rx_deg",
                       "err_ry_deg", "err_rz_deg", "corr_x_mm", "corr_y_mm", "corr_z_mm",
                       "corr_rx_deg", "corr_ry_deg", "corr_rz_deg", "observer_holding"});
  for (const sim::TaskSpaceSample& s : run.samples) {
    csv.Row({s.t_s, s.W_p_des.x(), s.W_p_des.y(), s.W_p_des.z(), s.W_p_true.x(), s.W_p_true.y(),
             s.W_p_true.z(), 1e3 * s.W_e_p.x(), 1e3 * s.W_e_p.y(), 1e3 * s.W_e_p.z(),
             kDeg * s.W_e_r.x(), kDeg * s.W_e_r.y(), kDeg * s.W_e_r.z(), 1e3 * s.B_xi_Bk[0],
             1e3 * s.B_xi_Bk[1], 1e3 * s.B_xi_Bk[2], kDeg * s.B_xi_Bk[3], kDeg * s.B_xi_Bk[4],
             kDeg * s.B_xi_Bk[5], s.observer_holding ? 1.0 : 0.0});
  }
  csv.Close();
}

}  // namespace mocomp::io
