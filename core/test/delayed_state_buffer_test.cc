#include "mocomp/core/delayed_state_buffer.h"

#include <gtest/gtest.h>

namespace mocomp {
namespace {

// Appending in place keeps time order, forgets the oldest entry when full and leaves the entry
// before the new one as it was (the IMU step propagates from it into the new one).
TEST(DelayedStateBuffer, AppendsInPlaceAndForgetsTheOldestWhenFull) {
  DelayedStateBuffer buffer(3);
  for (int k = 0; k < 5; ++k) {
    EkfBufferEntry& e = buffer.Append();
    e.t_s = k;
    e.P(0, 0) = 10.0 * k;
    ASSERT_GE(buffer.size(), 1);
    if (k > 0) EXPECT_EQ(buffer.At(buffer.size() - 2).t_s, k - 1);
  }
  ASSERT_EQ(buffer.size(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(buffer.At(k).t_s, k + 2);
    EXPECT_EQ(buffer.At(k).P(0, 0), 10.0 * (k + 2));
  }
  EXPECT_EQ(buffer.FindIndex(3.5), 1);
  // An entry inserted between keeps the order; the buffer being full, the oldest goes.
  EkfBufferEntry mid;
  mid.t_s = 3.5;
  ASSERT_TRUE(buffer.InsertAfter(1, mid));
  ASSERT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.At(0).t_s, 3.0);
  EXPECT_EQ(buffer.At(1).t_s, 3.5);
  EXPECT_EQ(buffer.At(2).t_s, 4.0);
}

}  // namespace
}  // namespace mocomp
