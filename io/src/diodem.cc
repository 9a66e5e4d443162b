#include "mocomp/io/diodem.h"

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/io/csv_reader.h"
#include "mocomp/io/session_io.h"

namespace mocomp::io {
namespace {

// The rows of a DIODEM CSV ('#' comment lines, a header, then numbers; an empty field is NaN),
// with the columns asked for by name.
std::vector<std::vector<double>> ReadColumns(const std::string& path,
                                             const std::vector<std::string>& names,
                                             double* rate_hz) {
  std::vector<int> index(names.size(), -1);
  std::vector<std::vector<double>> rows;
  bool have_header = false;
  ForEachCsvLine(path, [&](const std::vector<std::string_view>& f, int line) {
    if (!f.empty() && !f[0].empty() && f[0].front() == '#') {
      const std::string text(f[0]);
      const auto pos = text.find("sampling frequency:");
      if (pos != std::string::npos) *rate_hz = std::atof(text.c_str() + pos + 19);
      return;
    }
    if (f.size() == 1 && f[0].empty()) return;
    if (!have_header) {
      for (size_t c = 0; c < f.size(); ++c) {
        for (size_t k = 0; k < names.size(); ++k) {
          if (f[c] == names[k]) index[k] = static_cast<int>(c);
        }
      }
      for (size_t k = 0; k < names.size(); ++k) {
        MOCOMP_THROW_UNLESS(index[k] >= 0,
                            path << ":" << line << ": column " << names[k] << " not found");
      }
      have_header = true;
      return;
    }
    std::vector<double> row(names.size());
    for (size_t k = 0; k < names.size(); ++k) {
      MOCOMP_THROW_UNLESS(static_cast<size_t>(index[k]) < f.size(),
                          path << ":" << line << ": " << f.size() << " columns, too few");
      const std::string_view v = f[static_cast<size_t>(index[k])];
      row[k] = v.empty() ? std::numeric_limits<double>::quiet_NaN()
                         : ParseCsvNumber(v, path, line, names[k].c_str());
    }
    rows.push_back(row);
  });
  MOCOMP_THROW_UNLESS(have_header, path << ": no header line");
  MOCOMP_THROW_UNLESS(*rate_hz > 0.0, path << ": no '# sampling frequency: N' line");
  return rows;
}

}  // namespace

TrackingSession ReadDiodem(const std::string& omc_csv, const std::string& imu_csv,
                           const DiodemConversionOptions& o, DiodemInfo* info) {
  MOCOMP_THROW_UNLESS(o.segment >= 1 && o.segment <= 5, "DIODEM: segment must be 1 to 5");
  const std::string seg = "seg" + std::to_string(o.segment);
  std::vector<std::string> imu_cols, omc_cols;
  for (const char* q : {"acc", "gyr"}) {
    for (const char* a : {"x", "y", "z"}) imu_cols.push_back(seg + "_" + q + "_" + a);
  }
  for (int m = 1; m <= 4; ++m) {
    for (const char* a : {"x", "y", "z"})
      omc_cols.push_back(seg + "_marker" + std::to_string(m) + "_" + a);
  }
  double imu_rate = 0.0, omc_rate = 0.0;
  const auto imu = ReadColumns(imu_csv, imu_cols, &imu_rate);
  const auto omc = ReadColumns(omc_csv, omc_cols, &omc_rate);
  DiodemInfo in;

  TrackingSession s;
  s.filter = RecordingFilterOptions();
  for (size_t n = 0; n < imu.size(); ++n) {
    ImuSample x;
    x.t_s = static_cast<double>(n) / imu_rate;
    x.U_a = Eigen::Vector3d(imu[n][0], imu[n][1], imu[n][2]);
    x.U_w = Eigen::Vector3d(imu[n][3], imu[n][4], imu[n][5]);
    s.imu.push_back(x);
  }
  in.imu_samples = static_cast<int>(s.imu.size());

  auto marker = [&](size_t n, int m) {
    return Eigen::Vector3d(omc[n][3 * m], omc[n][3 * m + 1], omc[n][3 * m + 2]);
  };
  // The tracker fills occlusions by straight lines: a second difference of exactly zero.
  auto interpolated = [&](size_t n, int m) {
    if (n == 0 || n + 1 >= omc.size()) return false;
    const Eigen::Vector3d d2 = marker(n + 1, m) - 2.0 * marker(n, m) + marker(n - 1, m);
    return d2.allFinite() && d2.cwiseAbs().maxCoeff() < 1e-12;
  };
  // Geometry: each marker in the frame of markers 1-3, median over the complete frames.
  std::vector<std::vector<double>> coords(12);
  for (size_t n = 0; n < omc.size(); ++n) {
    bool ok = true;
    for (int m = 0; m < 4; ++m) ok = ok && marker(n, m).allFinite() && !interpolated(n, m);
    if (!ok) continue;
    const Eigen::Vector3d x = (marker(n, 1) - marker(n, 0)).normalized();
    const Eigen::Vector3d z = x.cross(marker(n, 2) - marker(n, 0)).normalized();
    Eigen::Matrix3d R;
    R << x, z.cross(x), z;
    for (int m = 0; m < 4; ++m) {
      const Eigen::Vector3d c = R.transpose() * (marker(n, m) - marker(n, 0));
      for (int a = 0; a < 3; ++a) coords[3 * m + a].push_back(c[a]);
    }
  }
  MOCOMP_THROW_UNLESS(coords[0].size() >= 10, omc_csv
                                                  << ": fewer than 10 frames with all 4 markers of "
                                                  << seg << ": no geometry");
  for (int m = 0; m < 4; ++m) {
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a) {
      std::vector<double>& v = coords[3 * m + a];
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      c[a] = v[v.size() / 2];
    }
    s.filter.target.markers.push_back(c);
  }
  for (size_t n = 0; n < omc.size(); ++n) {
    OtsFrame f;
    f.t_rx_s = static_cast<double>(n) / omc_rate + o.latency_s;
    for (int m = 0; m < 4; ++m) {
      const Eigen::Vector3d p = marker(n, m);
      if (!p.allFinite()) {
        ++in.markers_missing;
        continue;
      }
      if (interpolated(n, m)) {
        ++in.markers_interpolated;
        continue;
      }
      f.Add({m, p, 1.0});
    }
    if (f.num_markers > 0) {
      s.ots.push_back(f);
      ++in.frames;
    }
  }
  OtsImuEkfOptions& fo = s.filter;
  fo.imu = o.imu;
  fo.imu.rate_hz = imu_rate;
  fo.ots.latency_s = o.latency_s;
  fo.ots.noise_lateral_m = fo.ots.noise_along_m = o.marker_noise_m;
  fo.W_g = Eigen::Vector3d(0.0, 0.0, -9.81);
  fo.O_T_U = Pose::Identity();
  s.filter.ots.rate_hz = omc_rate;
  if (info) *info = in;
  return s;
}

}  // namespace mocomp::io
