#ifndef MOCOMP_TEST_TESTING_MOCOMP_TESTING_H_
#define MOCOMP_TEST_TESTING_MOCOMP_TESTING_H_

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mocomp/core/frames.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp::testing {

// Passes when A and B differ by at most tol_m in translation and tol_rad in rotation.
::testing::AssertionResult IsNearPose(const Pose& A, const Pose& B, double tol_m, double tol_rad);

// A random pose with translation in [-scale_m, scale_m]^3 and any rotation.
Pose RandomPose(std::mt19937_64* rng, double scale_m = 1.0);

// The MIRO-like DH table of DESIGN.md section 6, with small non-zero a and joint offsets so
// that every term of the DH product is exercised.
std::vector<DhJoint> MiroLikeDh();

// A posture in the middle of the MIRO-like arm's workspace (rad).
JointVector MidPosture();

// The shared/ folder with data/real, or "" when it is absent (the caller skips and says so).
std::string SharedDir();

// The message of the std::invalid_argument that f() throws, or "" when it returns: bad input
// must fail with a message that names the problem, and a test looks for it there.
template <class F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace mocomp::testing

#endif  // MOCOMP_TEST_TESTING_MOCOMP_TESTING_H_
