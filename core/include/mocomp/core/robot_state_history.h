#ifndef MOCOMP_CORE_ROBOT_STATE_HISTORY_H_
#define MOCOMP_CORE_ROBOT_STATE_HISTORY_H_

#include <vector>

#include "mocomp/core/frames.h"

namespace mocomp {

// A bounded history of link-side joint positions at the robot rate, so that a delayed
// measurement can be compared with the robot's state at its physical time (paper eq. 7, 10).
// The memory is reserved at construction; Push and Interpolate do not allocate or throw.
class RobotStateHistory {
 public:
  // capacity: number of states kept (>= 2). num_joints: size of each q.
  RobotStateHistory(int capacity, int num_joints);

  // Appends a state. Returns false (and stores nothing) for a time that does not increase or a
  // non-finite q.
  bool Push(double t_s, const JointVector& q);

  // q at time t_s, linearly interpolated between the two states around it. Returns false when
  // t_s is older than the oldest state or newer than the newest one.
  bool Interpolate(double t_s, JointVector* q) const;

  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  double oldest_time() const;
  double newest_time() const;
  void Clear() { size_ = 0; }

 private:
  int Index(int k) const;  // k-th oldest entry

  int capacity_;
  int num_joints_;
  int head_ = 0;  // next slot to write
  int size_ = 0;
  std::vector<double> t_;
  std::vector<JointVector> q_;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_ROBOT_STATE_HISTORY_H_
