#include "mocomp/core/robot_state_history.h"

#include <cmath>
#include <limits>

#include "mocomp/core/check.h"

namespace mocomp {

RobotStateHistory::RobotStateHistory(int capacity, int num_joints)
    : capacity_(capacity), num_joints_(num_joints) {
  MOCOMP_THROW_UNLESS(capacity >= 2, "RobotStateHistory: capacity must be >= 2");
  MOCOMP_THROW_UNLESS(num_joints >= 1 && num_joints <= kMaxJoints,
                      "RobotStateHistory: 1 to " << kMaxJoints << " joints expected");
  t_.assign(capacity, 0.0);
  q_.assign(capacity, JointVector::Zero(num_joints));
}

int RobotStateHistory::Index(int k) const {
  return (head_ - size_ + k + capacity_) % capacity_;
}

double RobotStateHistory::oldest_time() const {
  return size_ ? t_[Index(0)] : std::numeric_limits<double>::quiet_NaN();
}

double RobotStateHistory::newest_time() const {
  return size_ ? t_[Index(size_ - 1)] : std::numeric_limits<double>::quiet_NaN();
}

bool RobotStateHistory::Push(double t_s, const JointVector& q) {
  if (!std::isfinite(t_s) || q.size() != num_joints_ || !q.allFinite()) return false;
  if (size_ > 0 && !(t_s > newest_time())) return false;
  t_[head_] = t_s;
  q_[head_] = q;
  head_ = (head_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
  return true;
}

bool RobotStateHistory::Interpolate(double t_s, JointVector* q) const {
  if (size_ == 0 || !std::isfinite(t_s)) return false;
  if (t_s < oldest_time() || t_s > newest_time()) return false;
  // Binary search for the last entry with t <= t_s.
  int lo = 0, hi = size_ - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (t_[Index(mid)] <= t_s) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  const int a = Index(lo);
  if (lo == size_ - 1) {
    *q = q_[a];
    return true;
  }
  const int b = Index(lo + 1);
  const double s = (t_s - t_[a]) / (t_[b] - t_[a]);
  *q = q_[a] + s * (q_[b] - q_[a]);
  return true;
}

}  // namespace mocomp
