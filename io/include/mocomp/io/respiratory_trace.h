#ifndef MOCOMP_IO_RESPIRATORY_TRACE_H_
#define MOCOMP_IO_RESPIRATORY_TRACE_H_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace mocomp::io {

// A respiratory trace of Krilavicius et al. (shared/data/real/resp_krilavicius_extmarkers):
// ';'-separated with decimal commas, "Frame";"Timestamp";"x";"y";"z" in mm, a terminator line of
// zeros. Time comes from the frame counter (60 per second), since some time stamps are corrupt.
struct Trace {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> p_m;
};
Trace ReadRespiratoryTrace(const std::string& path);

}  // namespace mocomp::io

#endif  // MOCOMP_IO_RESPIRATORY_TRACE_H_
