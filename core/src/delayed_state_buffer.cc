#include "mocomp/core/delayed_state_buffer.h"

namespace mocomp {

bool DelayedStateBuffer::InsertAfter(int k, const EkfBufferEntry& e) {
  if (size_ == capacity_) {  // forget the oldest entry
    head_ = (head_ + 1) % capacity_;
    --size_;
    --k;
    if (k < -1) return false;
  }
  for (int i = size_; i > k + 1; --i) At(i) = At(i - 1);
  At(k + 1) = e;
  ++size_;
  return true;
}

EkfBufferEntry& DelayedStateBuffer::Append() {
  if (size_ == capacity_) {
    head_ = (head_ + 1) % capacity_;
    --size_;
  }
  return At(size_++);
}

int DelayedStateBuffer::FindIndex(double t) const {
  int lo = 0, hi = size_ - 1;
  if (size_ == 0 || t < At(0).t_s) return -1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (At(mid).t_s <= t) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  return lo;
}

}  // namespace mocomp
