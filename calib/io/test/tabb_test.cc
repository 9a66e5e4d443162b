#include "mocomp/calib/io/tabb.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "mocomp/core/se3.h"

namespace mocomp::calib {
namespace {

const std::string kTabb = std::string(MOCOMP_SOURCE_DIR) + "/../shared/data/real/rwhe_tabb_opencv";

TEST(Tabb, CeresFitsBetterThanOpenCvAndFlagsTheKnownOutlier) {
  if (!std::filesystem::is_directory(kTabb)) GTEST_SKIP() << kTabb << " not found: Tabb not run";
  const TabbData d = ReadTabb(kTabb);
  ASSERT_EQ(d.pairs.A.size(), 88u);
  PosePairProblem p = d.pairs;
  p.sigma_m = 5e-3;  // the data fit to about 10 mm / 0.3 deg
  p.sigma_rad = 5e-3;
  const PosePairSummary s = SolveAxZb(p);
  ASSERT_TRUE(s.converged);
  // The pose the authors call a genuine outlier (index 76) is flagged.
  EXPECT_NE(std::find(s.outliers.begin(), s.outliers.end(), 76), s.outliers.end());
  const PoseDistance dX = Distance(s.X, d.X_reference), dZ = Distance(s.Z, d.Z_reference);
  printf(
      "Tabb: X differs from the reference by %.2f mm, %.3f deg; Z by %.2f mm, %.3f deg; "
      "pair RMS %.2f mm %.3f deg; %zu outliers\n",
      1e3 * dX.translation_m, dX.rotation_rad * 180 / M_PI, 1e3 * dZ.translation_m,
      dZ.rotation_rad * 180 / M_PI, 1e3 * s.rms_translation_m, s.rms_rotation_rad * 180 / M_PI,
      s.outliers.size());
  const auto ours = AxZbResidualRms(d.pairs, s.X, s.Z);
  const auto ref = AxZbResidualRms(d.pairs, d.X_reference, d.Z_reference);
  for (const char* m : {"shah", "li"}) {
    Pose X, Z;
    ASSERT_TRUE(ClosedFormAxZb(d.pairs.A, d.pairs.B, m, &X, &Z));
    const auto cv = AxZbResidualRms(d.pairs, X, Z);
    printf("  opencv %s: pair RMS %.2f mm %.3f deg\n", m, 1e3 * cv.first, cv.second * 180 / M_PI);
    EXPECT_LT(ours.first, cv.first) << m;
  }
  printf("  mocomp: pair RMS %.2f mm %.3f deg; reference %.2f mm %.3f deg\n", 1e3 * ours.first,
         ours.second * 180 / M_PI, 1e3 * ref.first, ref.second * 180 / M_PI);
  // In the pose-pair metric it solves for, it fits the data better than the authors' own
  // reprojection-error solution (which it differs from by about 5 cm along poorly determined
  // directions, see the README).
  EXPECT_LT(ours.first, ref.first);
  EXPECT_LT(dX.rotation_rad, 1.0 * M_PI / 180.0);
  EXPECT_LT(dZ.rotation_rad, 1.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace mocomp::calib
