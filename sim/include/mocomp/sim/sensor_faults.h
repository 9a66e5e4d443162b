#ifndef MOCOMP_SIM_SENSOR_FAULTS_H_
#define MOCOMP_SIM_SENSOR_FAULTS_H_

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "mocomp/core/fields.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/ots_stream.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp::sim {

// Faults of the target's sensors in the closed loop (issue 20), between the simulated sensors
// and the EKF: what a cable, a driver or a network does to the streams.
enum class SensorFaultKind {
  kImuDropout,     // no IMU samples
  kImuClockJump,   // IMU stamps off by `magnitude` s (either sign) for the duration
  kImuNaN,         // IMU samples of NaN
  kOtsDuplicate,   // every frame delivered twice
  kOtsOutOfOrder,  // every other frame delivered after the next one
  kOtsLate,        // frames delivered `magnitude` s late (0: twice the latency), stamps right
  kOtsNaN,         // frames whose markers are NaN
  kMarkerSwap,     // markers 0 and 1 carry each other's index (mislabelled)
  kReflection,     // marker 0 seen `magnitude` m off (0: 20 mm) along the OTS world's x
};

// Parses "imu-dropout", "imu-clock-jump", "imu-nan", "ots-duplicate", "ots-out-of-order",
// "ots-late", "ots-nan", "marker-swap", "reflection"; false for anything else.
bool ParseSensorFaultKind(const std::string& name, SensorFaultKind* kind);
const char* SensorFaultKindName(SensorFaultKind kind);
// The names as a list for an error message ("imu-dropout, ... or reflection").
const char* SensorFaultKindNames();

}  // namespace mocomp::sim

// A scenario file names a fault's kind.
namespace mocomp {
template <>
struct FieldNames<sim::SensorFaultKind> {
  static bool Parse(const std::string& name, sim::SensorFaultKind* k) {
    return sim::ParseSensorFaultKind(name, k);
  }
  static std::string Name(const sim::SensorFaultKind& k) { return sim::SensorFaultKindName(k); }
  static const char* Expected() { return sim::SensorFaultKindNames(); }
};
}  // namespace mocomp

namespace mocomp::sim {

struct SensorFault {
  SensorFaultKind kind = SensorFaultKind::kImuDropout;
  double start_s = 0.0;  // motion time
  double duration_s = 0.0;
  double magnitude = 0.0;  // s or m, by kind (see above)
  bool IsValid(std::string* why) const;

  // An entry of a scenario's `faults:` list.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind);
    a->Visit("start_s", &start_s);
    a->Visit("duration_s", &duration_s);
    a->Visit("magnitude", &magnitude);
  }
};

// Applies the faults, in simulation time (motion time + settle_s). Frames go out as
// deliveries (the time they reach the EKF, the frame) in the order of delivery.
class SensorFaultInjector {
 public:
  SensorFaultInjector(std::vector<SensorFault> faults, double settle_s, const OtsStream& ots);

  // The sample the EKF receives for the one taken at t_s; false when none (a dropout).
  bool Imu(double t_s, ImuSample* sample) const;
  // A frame taken (received by the OTS at frame.t_rx_s) into the delivery queue.
  void Frame(const OtsFrame& frame);
  // Hands over every frame due at or before t_s.
  template <class Deliver>
  void DeliverDue(double t_s, Deliver&& deliver) {
    while (!queue_.empty() && queue_.front().first <= t_s + 1e-12) {
      deliver(queue_.front().second);
      queue_.pop_front();
    }
  }

  // Whether the EKF's counters (or the supervisor) show this fault: the counters each kind
  // moves when it is noticed. The first fault's kind.
  static int64_t DetectionSignal(SensorFaultKind kind, const OtsImuEkfCounters& c, bool holding);
  const std::vector<SensorFault>& faults() const { return faults_; }

 private:
  bool Active(SensorFaultKind kind, double t_s, const SensorFault** fault) const;
  void Push(double deliver_s, const OtsFrame& frame);

  std::vector<SensorFault> faults_;
  double settle_s_;
  OtsStream ots_;
  std::deque<std::pair<double, OtsFrame>> queue_;
  int frames_in_window_ = 0;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_SENSOR_FAULTS_H_
