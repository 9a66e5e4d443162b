#ifndef MOCOMP_CORE_DELAYED_STATE_BUFFER_H_
#define MOCOMP_CORE_DELAYED_STATE_BUFFER_H_

#include <vector>

#include <Eigen/Core>

#include "mocomp/core/ekf_model.h"

namespace mocomp {

// One entry of the EKF's past: a time, the IMU inputs there, the state and its covariance.
struct EkfBufferEntry {
  double t_s = 0.0;
  // An IMU sample (its accelerometer reading can be a measurement), not an entry inserted at a
  // frame's time.
  bool imu_sample = false;
  Eigen::Vector3d U_w = Eigen::Vector3d::Zero(), U_a = Eigen::Vector3d::Zero();
  EkfState x;
  Matrix21d P = Matrix21d::Zero();
};

// The EKF's delayed-state buffer (DESIGN.md section 3): the entries of the last span of time in
// time order, in a ring of fixed capacity allocated once, so that a delayed OTS frame can be
// fused at its physical time and the filter re-propagated from there. Index 0 is the oldest.
class DelayedStateBuffer {
 public:
  explicit DelayedStateBuffer(int capacity) : ring_(capacity), capacity_(capacity) {}

  int size() const { return size_; }
  EkfBufferEntry& At(int k) { return ring_[(head_ + k) % capacity_]; }
  const EkfBufferEntry& At(int k) const { return ring_[(head_ + k) % capacity_]; }
  // The last index whose time is <= t, or -1.
  int FindIndex(double t) const;
  // Inserts e after index k (k = size() - 1: appends), keeping the order; when full the oldest
  // entry goes first. False when the place itself was the oldest and is gone.
  bool InsertAfter(int k, const EkfBufferEntry& e);
  // Appends an entry, to be filled in place, and returns it (it keeps what the ring slot held
  // before): an entry is 4 kB and the IMU step appends one at every sample, so building it
  // aside and copying it in was a tenth of that step. When full the oldest entry goes first;
  // the entry before the new one stays valid when the capacity is at least 2.
  EkfBufferEntry& Append();

 private:
  std::vector<EkfBufferEntry> ring_;
  int capacity_ = 0, head_ = 0, size_ = 0;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_DELAYED_STATE_BUFFER_H_
