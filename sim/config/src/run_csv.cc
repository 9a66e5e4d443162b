#include "mocomp/sim/config/run_csv.h"

#include <cmath>
#include <vector>

#include "mocomp/io/csv_writer.h"

namespace mocomp::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// The columns before the shared block, the shared block and the hold flag.
std::vector<std::string> Columns(std::vector<std::string> leading, const std::string& hold) {
  for (const char* c :
       {"err_x_mm", "err_y_mm", "err_z_mm", "err_rx_deg", "err_ry_deg", "err_rz_deg", "corr_x_mm",
        "corr_y_mm", "corr_z_mm", "corr_rx_deg", "corr_ry_deg", "corr_rz_deg"}) {
    leading.emplace_back(c);
  }
  leading.push_back(hold);
  return leading;
}

void AppendMm(const Eigen::Vector3d& v_m, std::vector<double>* row) {
  for (int i = 0; i < 3; ++i) row->push_back(1e3 * v_m[i]);
}
void AppendDeg(const Eigen::Vector3d& v_rad, std::vector<double>* row) {
  for (int i = 0; i < 3; ++i) row->push_back(kDeg * v_rad[i]);
}

// The shared block and the hold flag.
void AppendErrorAndCorrection(const Eigen::Vector3d& W_e_p, const Eigen::Vector3d& W_e_r,
                              const Vector6d& B_xi_Bk, bool holding, std::vector<double>* row) {
  AppendMm(W_e_p, row);
  AppendDeg(W_e_r, row);
  AppendMm(B_xi_Bk.head<3>(), row);
  AppendDeg(B_xi_Bk.tail<3>(), row);
  row->push_back(holding ? 1.0 : 0.0);
}

}  // namespace

void WriteTaskSpaceRunCsv(const std::string& path, const TaskSpaceRun& run) {
  io::CsvWriter csv(
      path, Columns({"t_s", "des_x_m", "des_y_m", "des_z_m", "true_x_m", "true_y_m", "true_z_m"},
                    "observer_holding"));
  std::vector<double> row;
  for (const TaskSpaceSample& s : run.samples) {
    row = {s.t_s,          s.W_p_des.x(),  s.W_p_des.y(), s.W_p_des.z(),
           s.W_p_true.x(), s.W_p_true.y(), s.W_p_true.z()};
    AppendErrorAndCorrection(s.W_e_p, s.W_e_r, s.B_xi_Bk, s.observer_holding, &row);
    csv.Row(row);
  }
  csv.Close();
}

void WriteMotionCompensationRunCsv(const std::string& path, const MotionCompensationRun& run) {
  io::CsvWriter csv(path, Columns({"t_s", "motion_x_mm", "motion_y_mm", "motion_z_mm",
                                   "motion_rx_deg", "motion_ry_deg", "motion_rz_deg"},
                                  "holding"));
  std::vector<double> row;
  for (const MotionCompensationSample& s : run.samples) {
    row = {s.t_s};
    AppendMm(s.W_p_motion, &row);
    AppendDeg(s.W_r_motion, &row);
    AppendErrorAndCorrection(s.W_e_p, s.W_e_r, s.B_xi_Bk, s.holding, &row);
    csv.Row(row);
  }
  csv.Close();
}

}  // namespace mocomp::sim
