#include "report_util.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "json_fields.h"
#include "subprocess.h"

namespace mocomp::tools {
namespace {

std::string Format(double x, int precision) {
  if (std::isnan(x)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << x;
  return os.str();
}

}  // namespace

nlohmann::json FilterModelJson(const sim::TrackingScenario& target) {
  return ToJson(target.filter_motion);
}

std::string FilterModelText(const sim::TrackingScenario& target) {
  const AccelerationModel model = target.filter_motion.acceleration_model;
  std::ostringstream os;
  if (!target.filter_motion.motion_bank.empty()) {
    os << "motion bank";
    for (const MotionPrior& prior : target.filter_motion.motion_bank)
      os << " " << MotionPriorName(prior);
  } else {
    os << AccelerationModelName(model);
    if (model == AccelerationModel::kStateWithJerkPrior) {
      os << " (jerk " << target.filter_motion.jerk_density << " m/s^3/sqrt(Hz))";
    } else if (model == AccelerationModel::kStateWithSnapPrior) {
      os << " (snap " << target.filter_motion.snap_density << " m/s^4/sqrt(Hz))";
    }
  }
  if (target.filter_motion.process_noise.time_constant_s > 0.0) {
    os << ", process noise matched to the NIS ("
       << target.filter_motion.process_noise.time_constant_s << " s)";
  }
  return os.str();
}

nlohmann::json TargetSensorsJson(const sim::TrackingScenario& target) {
  return {{"imu_rate_hz", target.imu.rate_hz},
          {"accel_noise_density", target.imu.accel_noise_density},
          {"gyro_noise_density", target.imu.gyro_noise_density},
          {"ots_rate_hz", target.ots.rate_hz},
          {"ots_latency_s", target.ots.latency_s}};
}

std::string TargetSensorsText(const sim::TrackingScenario& target) {
  constexpr double kStandardGravity = 9.80665;  // m/s^2 per g
  std::ostringstream os;
  os << std::setprecision(3) << "IMU " << target.imu.rate_hz << " Hz, accelerometer "
     << 1e3 * target.imu.accel_noise_density / kStandardGravity << " mg/sqrt(Hz), gyro "
     << target.imu.gyro_noise_density * 180.0 / M_PI << " deg/s/sqrt(Hz); OTS "
     << target.ots.rate_hz << " Hz, " << 1e3 * target.ots.latency_s << " ms late";
  return os.str();
}

nlohmann::json::json_pointer DottedPointer(const std::string& key, const std::string& prefix) {
  std::string p = prefix;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) p += "/" + part;
  return nlohmann::json::json_pointer(p);
}

nlohmann::json JsonNumber(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

void WriteJson(const std::string& path, const nlohmann::json& j) {
  std::ofstream f(path);
  f << std::setw(2) << j << "\n";
  if (!f) throw std::runtime_error(path + ": writing failed");
}

bool RunPlotScript(const std::string& kind, const std::string& dir) {
  // The package's source folder goes first on PYTHONPATH, so the plots come from the same
  // version of mocomp as this command.
  const char* old_path = std::getenv("PYTHONPATH");
  std::string path = MOCOMP_PYTHON_DIR;
  if (old_path != nullptr && *old_path != '\0') path += std::string(":") + old_path;
  std::string why;
  const int rc = RunProgram({MOCOMP_PYTHON_EXECUTABLE, "-m", "mocomp.plot", kind, dir},
                            {{"PYTHONPATH", path}}, &why);
  if (rc != 0) {
    std::cerr << "mocomp: plots not written (" << MOCOMP_PYTHON_EXECUTABLE << " -m mocomp.plot "
              << kind << " " << dir << ": " << (rc < 0 ? why : "exit status " + std::to_string(rc))
              << "); the data files are complete\n";
    return false;
  }
  return true;
}

void SeedStatistics::Add(const std::string& key, double value, bool higher_is_better) {
  Values& v = values_[key];
  v.v.push_back(value);
  v.higher_is_better = higher_is_better;
}

size_t SeedStatistics::Count(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? 0 : it->second.v.size();
}

double SeedStatistics::Median(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end() || it->second.v.empty()) return std::nan("");
  const double bad = it->second.higher_is_better ? -std::numeric_limits<double>::infinity()
                                                 : std::numeric_limits<double>::infinity();
  std::vector<double> v = it->second.v;
  for (double& x : v) {
    if (std::isnan(x)) x = bad;
  }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  const double m = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return std::isinf(m) ? std::nan("") : m;
}

double SeedStatistics::Worst(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end() || it->second.v.empty()) return std::nan("");
  const std::vector<double>& v = it->second.v;
  if (std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) return std::nan("");
  return it->second.higher_is_better ? *std::min_element(v.begin(), v.end())
                                     : *std::max_element(v.begin(), v.end());
}

std::string SeedStatistics::Cell(const std::string& key, int precision) const {
  std::string s = Format(Median(key), precision);
  if (Count(key) > 1) s += " (" + Format(Worst(key), precision) + ")";
  return s;
}

nlohmann::json SeedStatistics::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, v] : values_) {
    j[DottedPointer(key)] = JsonNumber(Median(key));
    j[DottedPointer(key, "/worst")] = JsonNumber(Worst(key));
  }
  return j;
}

}  // namespace mocomp::tools
