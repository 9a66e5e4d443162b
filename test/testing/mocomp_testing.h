#ifndef MOCOMP_TEST_TESTING_MOCOMP_TESTING_H_
#define MOCOMP_TEST_TESTING_MOCOMP_TESTING_H_

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mocomp/core/frames.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/sensor_samples.h"
#include "mocomp/core/serial_chain.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::testing {

// Passes when A and B differ by at most tol_m in translation and tol_rad in rotation.
::testing::AssertionResult IsNearPose(const Pose& A, const Pose& B, double tol_m, double tol_rad);

// The error of estimate against truth in the parameterisation of the calibrations' sigmas:
// translation (m), then the rotation of the frame itself, R_estimate = R_truth Exp(dtheta) (rad).
Vector6d PoseError(const Pose& estimate, const Pose& truth);

// A random pose with translation in [-scale_m, scale_m]^3 and any rotation.
Pose RandomPose(std::mt19937_64* rng, double scale_m = 1.0);

// The MIRO-like DH table of DESIGN.md section 6, with small non-zero a and joint offsets so
// that every term of the DH product is exercised.
std::vector<DhJoint> MiroLikeDh();

// A posture in the middle of the MIRO-like arm's workspace (rad).
JointVector MidPosture();

// Gravity in a tilted OTS world (|g| = 9.81 m/s^2), so that no test passes because W is level.
const Eigen::Vector3d kTiltedGravity(0.3, -9.6, 1.9);

// A target turning at a constant body rate while its origin moves on sines. The IMU sits at
// the origin of O (O_T_U = I), so its readings are exact and analytic.
struct AnalyticMotion {
  Eigen::Vector3d w_body{0.4, -0.3, 0.6};
  Eigen::Vector3d amp{0.05, 0.03, 0.04}, freq{0.7, 1.1, 0.5};
  Eigen::Vector3d origin{0.1, 0.2, 1.6};
  Eigen::Vector3d W_g = kTiltedGravity;
  Pose W_T_O(double t) const;
  Eigen::Vector3d Velocity(double t) const;
  ImuSample Imu(double t) const;
};

// Four markers in O, as on the simulated target.
MarkerBody AnalyticTarget();

// A session folder's content without the simulator (so that io's tests need no Bullet): the
// AnalyticMotion seen by a 500 Hz IMU and a 60 Hz OTS 30 ms late, with fixed-seed noise
// (0.1 mm per marker, 0.02 m/s^2 per accelerometer sample). Markers 2 and 3 are hidden from
// the frames taken in [hide_from_s, hide_to_s). The truth is written at the IMU's rate.
TrackingSession AnalyticSession(double duration_s, double hide_from_s = -1.0,
                                double hide_to_s = -1.0);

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
