#include "mocomp/io/respiratory_trace.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mocomp/core/check.h"

namespace mocomp::io {
namespace {

constexpr double kFrameRateHz = 60.0;  // the trace's frame counter

}  // namespace

Trace ReadRespiratoryTrace(const std::string& path) {
  std::ifstream f(path);
  MOCOMP_THROW_UNLESS(f.is_open(), path << ": cannot open (the respiratory traces are in "
                                           "shared/data/real/resp_krilavicius_extmarkers)");
  Trace trace;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      MOCOMP_THROW_UNLESS(line.find("Frame") != std::string::npos,
                          path << ":1: header \"Frame\";\"Timestamp\";\"x\";\"y\";\"z\" expected");
      continue;
    }
    if (line.empty()) continue;
    for (char& c : line) {
      if (c == ',') c = '.';
    }
    std::stringstream ss(line);
    std::string field;
    std::vector<double> v;
    while (std::getline(ss, field, ';')) {
      try {
        size_t used = 0;
        v.push_back(std::stod(field, &used));
      } catch (const std::exception&) {
        throw std::invalid_argument(path + ":" + std::to_string(n) + ": '" + field +
                                    "' is not a number");
      }
    }
    MOCOMP_THROW_UNLESS(v.size() == 5,
                        path << ":" << n << ": 5 fields expected, " << v.size() << " found");
    if (v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 0 && v[4] == 0) break;  // terminator
    const double t = v[0] / kFrameRateHz;
    if (!trace.t_s.empty() && !(t > trace.t_s.back())) continue;  // a repeated frame
    trace.t_s.push_back(t);
    trace.p_m.push_back(1e-3 * Eigen::Vector3d(v[2], v[3], v[4]));
  }
  MOCOMP_THROW_UNLESS(trace.t_s.size() >= 4, path << ": fewer than 4 samples");
  return trace;
}

}  // namespace mocomp::io
