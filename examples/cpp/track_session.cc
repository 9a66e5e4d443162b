// Uses an installed mocomp from another project: runs the OTS/IMU EKF over a session folder
// sample by sample, as a real-time loop would, then the displacement observer for a few robot
// cycles. `track_session SESSION_DIR` prints the last pose and the filter's counters.
#include <cstdio>
#include <exception>
#include <vector>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/displacement_observer.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/serial_chain.h"
#include "mocomp/io/session_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SESSION_DIR\n", argv[0]);
    return 2;
  }
  mocomp::TrackingSession session;
  try {
    session = mocomp::io::ReadSession(argv[1], /*read_truth=*/false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }

  // The samples in the order of their time stamps (an IMU sample before a frame of the same
  // time, as `mocomp estimate` takes them).
  mocomp::OtsImuEkf ekf(session.filter);
  size_t next_frame = 0;
  for (const mocomp::ImuSample& imu : session.imu) {
    while (next_frame < session.ots.size() && session.ots[next_frame].t_rx_s < imu.t_s) {
      ekf.AddOtsFrame(session.ots[next_frame++]);
    }
    ekf.AddImu(imu);
  }
  if (!ekf.initialised()) {
    std::fprintf(stderr, "the filter never started (no frame with 3 or more markers)\n");
    return 1;
  }
  const mocomp::Pose W_T_O = ekf.W_T_O();
  const mocomp::OtsImuEkfCounters& c = ekf.counters();
  std::printf(
      "t %.3f s: W_p_O = [%.4f, %.4f, %.4f] m; %lld IMU samples, %lld frames fused, "
      "%lld markers gated\n",
      ekf.time_s(), W_T_O.translation().x(), W_T_O.translation().y(), W_T_O.translation().z(),
      static_cast<long long>(c.imu_samples), static_cast<long long>(c.frames_fused),
      static_cast<long long>(c.markers_gated));

  // The displacement observer at 3 kHz on the shipped arm at rest, with a robot marker frame
  // every 50 cycles that shows a 1 mm error of the kinematics.
  const mocomp::ArmModel arm = mocomp::ArmModel::MiroLike();
  mocomp::DisplacementObserverOptions options;
  mocomp::DisplacementObserver observer(arm.Chain(), mocomp::Pose::Identity(),
                                        mocomp::Pose::Identity(), options);
  const mocomp::JointVector q = mocomp::JointVector::Constant(arm.num_joints(), 0.3);
  mocomp::Pose W_T_M = arm.Chain().ForwardKinematics(q);
  W_T_M.translation().x() += 1e-3;
  const double dt = 1.0 / options.robot_rate_hz;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * dt;
    observer.AddRobotState(t, q);
    if (k % 50 == 0 && t > options.ots.latency_s) observer.AddMarkerFrame(t, W_T_M);
    observer.Step(t, dt);
  }
  std::printf(
      "observer after 1 s: correction %.3f mm (the kinematics are 1 mm off), %lld "
      "frames accepted\n",
      1e3 * observer.B_T_Bk().translation().norm(),
      static_cast<long long>(observer.counters().accepted));
  return 0;
}
