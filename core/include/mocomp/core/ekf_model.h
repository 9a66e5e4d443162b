#ifndef MOCOMP_CORE_EKF_MODEL_H_
#define MOCOMP_CORE_EKF_MODEL_H_

// The models of the OTS/IMU EKF (paper IV): its state, the process model of one IMU interval
// with its error-state transition and noise, and the measurement models of a marker and of
// the accelerometer. The filter (ots_imu_ekf.h) and the smoother's tests use them.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocomp/core/frames.h"

namespace mocomp {

using Matrix15d = Eigen::Matrix<double, 15, 15>;
using Vector15d = Eigen::Matrix<double, 15, 1>;
using Matrix21d = Eigen::Matrix<double, 21, 21>;
using Vector21d = Eigen::Matrix<double, 21, 1>;

// How the filter uses the accelerometer.
enum class AccelerationModel {
  // Paper eq. (14): the specific force is the input of the prediction; the state is the
  // paper's 15 error states and the acceleration is an output only.
  kImuInput,
  // The acceleration of U in W is a state with a white-jerk prior and every accelerometer
  // sample is a 3-D measurement of it. With the prior the filter can trust the OTS instead of
  // a noisy accelerometer when the motion is smooth (breathing); the paper's input model has
  // no such prior and passes the accelerometer's white noise to the position.
  kStateWithJerkPrior,
  // The acceleration and the jerk are states with a white-snap prior: a smoother motion model
  // still, for motion whose jerk changes slowly too (0.297 against 0.322 mm RMS on the
  // simulated hand-held session, 0.55 against 0.62 mm on DIODEM's real human motion; not on
  // the real breathing trace, whose irregular motion suits the jerk prior better; README).
  kStateWithSnapPrior,
};

// The names used in config files: "imu-input", "acceleration-state" and "jerk-state". Parse
// returns false for another name; AccelerationModelNames() lists them for an error message.
const char* AccelerationModelName(AccelerationModel model);
bool ParseAccelerationModel(const std::string& name, AccelerationModel* model);
const char* AccelerationModelNames();

// The state of paper eq. (13): pose and velocity of the IMU frame U in the OTS world W and the
// IMU biases in U, plus the acceleration and the jerk of U in W. The error state is
// [dp, dtheta, dv, db_a, db_w, da, dj] (21), with the orientation error on the right:
// W_R_U = W_R_U_hat * Exp(dtheta). The first 15 are the paper's; the covariance's rows and
// columns of the states a model does not estimate are zero (a and j with
// AccelerationModel::kImuInput, j with kStateWithJerkPrior). The jerk is then zero too; with
// kImuInput the acceleration is an output, the last interval's specific force without gravity.
struct EkfState {
  Eigen::Vector3d W_p_U = Eigen::Vector3d::Zero();
  Eigen::Quaterniond W_q_U = Eigen::Quaterniond::Identity();
  Eigen::Vector3d W_v_U = Eigen::Vector3d::Zero();
  Eigen::Vector3d U_b_a = Eigen::Vector3d::Zero();  // accelerometer bias (m/s^2)
  Eigen::Vector3d U_b_w = Eigen::Vector3d::Zero();  // gyro bias (rad/s)
  Eigen::Vector3d W_a_U = Eigen::Vector3d::Zero();  // acceleration without gravity (m/s^2)
  Eigen::Vector3d W_j_U = Eigen::Vector3d::Zero();  // jerk (m/s^3)
};

// The pose W_T_U of a state, and a state's pose set from W_T_U (velocity and biases kept).
Pose ImuPose(const EkfState& x);
void SetImuPose(const Pose& W_T_U, EkfState* x);

// The process model of one IMU interval of length dt: the nominal state x0 moves to x1 with the
// interval's mean angular rate (bias corrected inside). With kImuInput the interval's mean
// specific force moves the position and velocity (gravity W_g) and x1.W_a_U is that
// acceleration; with the acceleration as a state, the acceleration and the jerk states move
// them (p += v dt + a dt^2/2 + j dt^3/6, ...) and U_a_mean is unused.
// When F_dx1_dx0 is given it receives the error-state transition (right perturbations).
void PropagateNominal(const EkfState& x0, const Eigen::Vector3d& U_w_mean,
                      const Eigen::Vector3d& U_a_mean, double dt, const Eigen::Vector3d& W_g,
                      AccelerationModel model, EkfState* x1, Matrix21d* F_dx1_dx0 = nullptr);

// The measurement model of one marker at U_p (in U): W_p = W_p_U + W_R_U U_p, with its Jacobian
// J_z_dx = [I, -W_R_U [U_p]x, 0, 0, 0, 0, 0] when requested.
Eigen::Vector3d PredictMarkerPosition(const EkfState& x, const Eigen::Vector3d& U_p,
                                      Eigen::Matrix<double, 3, 21>* J_z_dx = nullptr);

// The accelerometer's measurement model (acceleration as a state): the specific force in U,
// U_f = W_R_U^T (W_a_U - W_g) + U_b_a, with J_z_dx = [0, [U_f - U_b_a]x, 0, I, 0, W_R_U^T, 0].
Eigen::Vector3d PredictSpecificForce(const EkfState& x, const Eigen::Vector3d& W_g,
                                     Eigen::Matrix<double, 3, 21>* J_z_dx = nullptr);

// x [+] dx: p + dp, R Exp(dtheta), v + dv, biases + db, a + da, j + dj.
EkfState BoxPlus(const EkfState& x, const Vector21d& dx);

// The error-state indices of [dp, dtheta, dv, db_a, db_w, da, dj].
namespace ekf {
inline constexpr int kP = 0, kTh = 3, kV = 6, kBa = 9, kBw = 12, kA = 15, kJ = 18;
}  // namespace ekf

// The number of states of the integrator chain p, v, a, j that a model estimates: 0 with the
// IMU as input (p and v are driven by the specific force), 3 with a white-jerk prior, 4 with a
// white-snap prior.
int ChainOrder(AccelerationModel model);

// The number of error states a model estimates, the first of the 21: the IMU-input model leaves
// the acceleration and the jerk out (15), the acceleration state the jerk (18). The others' rows
// and columns of P stay zero.
int ActiveStates(AccelerationModel model);

// The white-noise densities of the process (the filter's options, see OtsImuEkfOptions).
struct EkfProcessNoise {
  double gyro_noise_density = 0.0;   // rad/s/sqrt(Hz)
  double accel_noise_density = 0.0;  // m/s^2/sqrt(Hz)
  double gyro_bias_walk = 0.0;       // rad/s^2/sqrt(Hz)
  double accel_bias_walk = 0.0;      // m/s^3/sqrt(Hz)
  double jerk_density = 0.0;         // m/s^3/sqrt(Hz), kStateWithJerkPrior
  double snap_density = 0.0;         // m/s^4/sqrt(Hz), kStateWithSnapPrior
};

// One IMU interval of the filter: PropagateNominal's state, and the covariance
// P1 = F P0 F^T + Q (F formed block by block, never as a 21 x 21 product). P0 and P1 must differ.
void PropagateWithCovariance(const EkfState& x0, const Matrix21d& P0,
                             const Eigen::Vector3d& U_w_mean, const Eigen::Vector3d& U_a_mean,
                             double dt, const Eigen::Vector3d& W_g, AccelerationModel model,
                             const EkfProcessNoise& noise, EkfState* x1, Matrix21d* P1);

// An update's P - K S K^T is symmetric but for rounding: the lower triangle is copied up.
void MirrorLowerTriangle(Matrix21d* P);

}  // namespace mocomp

#endif  // MOCOMP_CORE_EKF_MODEL_H_
