#include "mocomp/sim/sensor_faults.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

namespace mocomp::sim {
namespace {

constexpr std::pair<SensorFaultKind, const char*> kNames[] = {
    {SensorFaultKind::kImuDropout, "imu-dropout"},
    {SensorFaultKind::kImuClockJump, "imu-clock-jump"},
    {SensorFaultKind::kImuNaN, "imu-nan"},
    {SensorFaultKind::kOtsDuplicate, "ots-duplicate"},
    {SensorFaultKind::kOtsOutOfOrder, "ots-out-of-order"},
    {SensorFaultKind::kOtsLate, "ots-late"},
    {SensorFaultKind::kOtsNaN, "ots-nan"},
    {SensorFaultKind::kMarkerSwap, "marker-swap"},
    {SensorFaultKind::kReflection, "reflection"},
};

}  // namespace

bool ParseSensorFaultKind(const std::string& name, SensorFaultKind* kind) {
  for (const auto& [k, n] : kNames) {
    if (name == n) {
      *kind = k;
      return true;
    }
  }
  return false;
}

const char* SensorFaultKindNames() {
  static const std::string names = [] {
    std::string list;
    const size_t n = std::size(kNames);
    for (size_t i = 0; i < n; ++i) {
      list += (i == 0 ? "" : i + 1 < n ? ", " : " or ") + std::string(kNames[i].second);
    }
    return list;
  }();
  return names.c_str();
}

const char* SensorFaultKindName(SensorFaultKind kind) {
  for (const auto& [k, n] : kNames) {
    if (k == kind) return n;
  }
  return "?";
}

bool SensorFault::IsValid(std::string* why) const {
  if (!(std::isfinite(start_s) && duration_s > 0.0 && std::isfinite(duration_s) &&
        std::isfinite(magnitude))) {
    if (why) *why = "a fault needs a finite start_s, duration_s > 0 and a finite magnitude";
    return false;
  }
  return true;
}

SensorFaultInjector::SensorFaultInjector(std::vector<SensorFault> faults, double settle_s,
                                         const OtsStream& ots)
    : faults_(std::move(faults)), settle_s_(settle_s), ots_(ots) {}

bool SensorFaultInjector::Active(SensorFaultKind kind, double t_s,
                                 const SensorFault** fault) const {
  const double t_motion = t_s - settle_s_;
  for (const SensorFault& f : faults_) {
    if (f.kind == kind && t_motion >= f.start_s && t_motion < f.start_s + f.duration_s) {
      if (fault) *fault = &f;
      return true;
    }
  }
  return false;
}

bool SensorFaultInjector::Imu(double t_s, ImuSample* s) const {
  const SensorFault* f = nullptr;
  if (Active(SensorFaultKind::kImuDropout, t_s, nullptr)) return false;
  if (Active(SensorFaultKind::kImuClockJump, t_s, &f)) s->t_s += f->magnitude;
  if (Active(SensorFaultKind::kImuNaN, t_s, nullptr)) {
    s->U_w.setConstant(std::numeric_limits<double>::quiet_NaN());
    s->U_a.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return true;
}

void SensorFaultInjector::Push(double deliver_s, const OtsFrame& frame) {
  const auto at =
      std::upper_bound(queue_.begin(), queue_.end(), deliver_s,
                       [](double t, const std::pair<double, OtsFrame>& e) { return t < e.first; });
  queue_.insert(at, {deliver_s, frame});
}

void SensorFaultInjector::Frame(const OtsFrame& taken) {
  // The frame's physical time decides whether a fault is on.
  const double t = ots_.CaptureTime(taken.t_rx_s);
  OtsFrame f = taken;
  const SensorFault* fault = nullptr;
  if (Active(SensorFaultKind::kOtsNaN, t, nullptr)) {
    for (int m = 0; m < f.num_markers; ++m) {
      f.markers[m].W_p.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
  if (Active(SensorFaultKind::kMarkerSwap, t, nullptr)) {
    for (int m = 0; m < f.num_markers; ++m) {
      if (f.markers[m].marker == 0 || f.markers[m].marker == 1) f.markers[m].marker ^= 1;
    }
  }
  if (Active(SensorFaultKind::kReflection, t, &fault)) {
    const double off = fault->magnitude != 0.0 ? fault->magnitude : 0.020;
    for (int m = 0; m < f.num_markers; ++m) {
      if (f.markers[m].marker == 0) f.markers[m].W_p.x() += off;
    }
  }
  double deliver = f.t_rx_s;
  if (Active(SensorFaultKind::kOtsLate, t, &fault)) {
    deliver += fault->magnitude != 0.0 ? fault->magnitude : 2.0 * ots_.latency_s;
  }
  const bool reorder = Active(SensorFaultKind::kOtsOutOfOrder, t, nullptr);
  frames_in_window_ = reorder ? frames_in_window_ + 1 : 0;
  if (reorder && frames_in_window_ % 2 == 1) deliver += 1.5 / ots_.rate_hz;  // after the next
  Push(deliver, f);
  if (Active(SensorFaultKind::kOtsDuplicate, t, nullptr)) Push(deliver, f);
}

int64_t SensorFaultInjector::DetectionSignal(SensorFaultKind kind, const OtsImuEkfCounters& c,
                                             bool holding) {
  const int64_t hold = holding ? 1 : 0;
  switch (kind) {
    case SensorFaultKind::kImuDropout:
      return hold + c.frames_pending_dropped;
    case SensorFaultKind::kImuClockJump:
    case SensorFaultKind::kImuNaN:
      return hold + c.imu_rejected;
    case SensorFaultKind::kOtsDuplicate:
    case SensorFaultKind::kOtsOutOfOrder:
    case SensorFaultKind::kOtsLate:
      return hold + c.frames_out_of_order + c.frames_too_old;
    case SensorFaultKind::kOtsNaN:
      return hold + c.markers_dropped;
    case SensorFaultKind::kMarkerSwap:
    case SensorFaultKind::kReflection:
      return hold + c.markers_gated + c.reacquisitions;
  }
  return hold;
}

}  // namespace mocomp::sim
