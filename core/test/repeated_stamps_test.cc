#include "mocomp/core/repeated_stamps.h"

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"
#include "mocomp_testing.h"

namespace mocomp {
namespace {

TEST(RepeatedStamps, ARunOfEqualStampsBecomesItsMeanPose) {
  std::vector<StampedPose> p = {{0.00, MakePose({0.0, 0, 0})},
                                {0.01, MakePose({1.0, 0, 0}, {0, 0, 0.10})},
                                {0.01, MakePose({2.0, 0, 0}, {0, 0, 0.20})},
                                {0.02, MakePose({3.0, 0, 0})}};
  EXPECT_EQ(MergeRepeatedStamps(&p), 1);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[1].t_s, 0.01);
  EXPECT_TRUE(testing::IsNearPose(p[1].T, MakePose({1.5, 0, 0}, {0, 0, 0.15}), 1e-12, 1e-12));
  EXPECT_DOUBLE_EQ(p[2].T.translation().x(), 3.0);
  // Nothing to merge: unchanged.
  EXPECT_EQ(MergeRepeatedStamps(&p), 0);
  EXPECT_EQ(p.size(), 3u);
}

}  // namespace
}  // namespace mocomp
