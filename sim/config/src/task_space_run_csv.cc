#include "mocomp/sim/config/task_space_run_csv.h"

#include <cmath>

#include "mocomp/io/csv_writer.h"

namespace mocomp::sim {

void WriteTaskSpaceRunCsv(const std::string& path, const TaskSpaceRun& run) {
  constexpr double kDeg = 180.0 / M_PI;
  io::CsvWriter csv(
      path, {"t_s",        "des_x_m",     "des_y_m",     "des_z_m",     "true_x_m",
             "true_y_m",   "true_z_m",    "err_x_mm",    "err_y_mm",    "err_z_mm",
             "err_rx_deg", "err_ry_deg",  "err_rz_deg",  "corr_x_mm",   "corr_y_mm",
             "corr_z_mm",  "corr_rx_deg", "corr_ry_deg", "corr_rz_deg", "observer_holding"});
  for (const TaskSpaceSample& s : run.samples) {
    csv.Row({s.t_s,
             s.W_p_des.x(),
             s.W_p_des.y(),
             s.W_p_des.z(),
             s.W_p_true.x(),
             s.W_p_true.y(),
             s.W_p_true.z(),
             1e3 * s.W_e_p.x(),
             1e3 * s.W_e_p.y(),
             1e3 * s.W_e_p.z(),
             kDeg * s.W_e_r.x(),
             kDeg * s.W_e_r.y(),
             kDeg * s.W_e_r.z(),
             1e3 * s.B_xi_Bk[0],
             1e3 * s.B_xi_Bk[1],
             1e3 * s.B_xi_Bk[2],
             kDeg * s.B_xi_Bk[3],
             kDeg * s.B_xi_Bk[4],
             kDeg * s.B_xi_Bk[5],
             s.observer_holding ? 1.0 : 0.0});
  }
  csv.Close();
}

}  // namespace mocomp::sim
