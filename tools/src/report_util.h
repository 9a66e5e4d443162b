#ifndef MOCOMP_TOOLS_REPORT_UTIL_H_
#define MOCOMP_TOOLS_REPORT_UTIL_H_

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::tools {

// A finite number, or JSON null for NaN and infinities.
nlohmann::json JsonNumber(double x);

// The JSON pointer of a dotted key: "fast.observer.settle_time_s" -> /fast/observer/settle_time_s.
nlohmann::json::json_pointer DottedPointer(const std::string& dotted,
                                           const std::string& prefix = "");

// Runs `python -m mocomp.plot KIND DIR` (the plots of every experiment). Returns false, and
// says why on stderr, when it fails; the data files are written before.
bool RunPlotScript(const std::string& kind, const std::string& dir);

// The EKF's model of the target's motion, for a summary: the keys of a scenario's `filter:`
// section (MotionModelOptions::Serialize), so that it can be pasted into one.
nlohmann::json FilterModelJson(const sim::TrackingScenario& target);
// The same as text: "imu-input", "acceleration-state (jerk 0.5 m/s^3/sqrt(Hz))" or
// "jerk-state (snap 3 m/s^4/sqrt(Hz))".
std::string FilterModelText(const sim::TrackingScenario& target);

// The target's sensors, for a summary: {imu_rate_hz, accel_noise_density (m/s^2/sqrt(Hz)),
// gyro_noise_density (rad/s/sqrt(Hz)), ots_rate_hz, ots_latency_s}; the filter models them as
// they are (TargetSensors::FilterOptions).
nlohmann::json TargetSensorsJson(const sim::TrackingScenario& target);
// The same as text: "IMU 500 Hz, accelerometer 2.04 mg/sqrt(Hz), gyro 0.0498 deg/s/sqrt(Hz); OTS
// 60 Hz, 30 ms late".
std::string TargetSensorsText(const sim::TrackingScenario& target);

// Writes JSON to a file; throws std::runtime_error when writing fails.
void WriteJson(const std::string& path, const nlohmann::json& j);

// Figures of several seeded runs: the median and the worst value of each, by dotted key
// ("fast.observer.settle_time_s"). NaN counts as the worst value.
class SeedStatistics {
 public:
  // higher_is_better: the worst value is the smallest (a fraction inside bounds, say).
  void Add(const std::string& key, double value, bool higher_is_better = false);
  double Median(const std::string& key) const;
  double Worst(const std::string& key) const;
  size_t Count(const std::string& key) const;
  // "median" or, with more than one seed, "median (worst)".
  std::string Cell(const std::string& key, int precision) const;
  // {a: {b: median}} for every key "a.b", and the same under "worst".
  nlohmann::json ToJson() const;

 private:
  struct Values {
    std::vector<double> v;
    bool higher_is_better = false;
  };
  std::map<std::string, Values> values_;
};

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_REPORT_UTIL_H_
