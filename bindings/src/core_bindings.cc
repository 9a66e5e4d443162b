#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "mocomp/core/check.h"
#include "mocomp/core/differential_ik.h"
#include "mocomp/core/displacement_observer.h"
#include "mocomp/core/flexible_joint.h"
#include "mocomp/core/imu_setup.h"
#include "mocomp/core/motion_predictor.h"
#include "mocomp/core/ots_setup.h"
#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/se3.h"
#include "mocomp/core/serial_chain.h"

namespace py = pybind11;

namespace mocomp::bindings {

AccelerationModel AccelerationModelFromName(const std::string& name) {
  AccelerationModel model;
  if (!ParseAccelerationModel(name, &model)) {
    throw std::invalid_argument(std::string("acceleration_model: ") + AccelerationModelNames() +
                                ", not '" + name + "'");
  }
  return model;
}

Pose PoseFromMatrix(const Eigen::Matrix4d& M) {
  MOCOMP_THROW_UNLESS(M.allFinite(), "pose: non-finite entries");
  MOCOMP_THROW_UNLESS(M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-12),
                      "pose: the last row must be [0, 0, 0, 1]");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  MOCOMP_THROW_UNLESS(
      (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0,
      "pose: the rotation part is not a rotation matrix");
  Pose T = Pose::Identity();
  T.matrix() = M;
  return T;
}

py::array_t<double> PosesToArray(const std::vector<Pose>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto r = a.mutable_unchecked<3>();
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Matrix4d& M = poses[i].matrix();
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) r(i, j, k) = M(j, k);
    }
  }
  return a;
}

std::vector<Pose> PosesFromArray(const py::array_t<double>& a) {
  MOCOMP_THROW_UNLESS(a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4,
                      "poses: an N x 4 x 4 array expected");
  auto r = a.unchecked<3>();
  std::vector<Pose> out;
  out.reserve(static_cast<size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    Eigen::Matrix4d M;
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) M(j, k) = r(i, j, k);
    }
    try {
      out.push_back(PoseFromMatrix(M));
    } catch (const std::invalid_argument& e) {
      MOCOMP_THROW_UNLESS(false, "poses[" << i << "]: " << e.what());
    }
  }
  return out;
}

py::array_t<double> Matrices6ToArray(const std::vector<Matrix6d>& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.size()), py::ssize_t{6}, py::ssize_t{6}});
  auto r = a.mutable_unchecked<3>();
  for (size_t i = 0; i < m.size(); ++i) {
    for (int j = 0; j < 6; ++j) {
      for (int k = 0; k < 6; ++k) r(i, j, k) = m[i](j, k);
    }
  }
  return a;
}

py::array_t<double> VectorsToArray(const std::vector<Eigen::Vector3d>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k) r(i, k) = v[i][k];
  }
  return a;
}

std::vector<Eigen::Vector3d> RowsToVectors(const Eigen::MatrixXd& a, const char* what) {
  MOCOMP_THROW_UNLESS(a.cols() == 3 || a.size() == 0, what << ": an N x 3 array expected");
  std::vector<Eigen::Vector3d> v;
  for (Eigen::Index i = 0; i < a.rows(); ++i) v.push_back(a.row(i).transpose());
  return v;
}

namespace {

Eigen::Matrix4d ToMatrix(const Pose& T) { return T.matrix(); }

JointVector ToJoints(const Eigen::VectorXd& q, int n) {
  MOCOMP_THROW_UNLESS(q.size() == n, n << " joint values expected, got " << q.size());
  MOCOMP_THROW_UNLESS(q.allFinite(), "joint values must be finite");
  return q;
}

}  // namespace

void BindCore(py::module_& m) {
  m.def("Hat", &Hat, py::arg("w"), "[w]x, the skew matrix with Hat(w) @ v = cross(w, v).");
  m.def("ExpSo3", &ExpSo3, py::arg("phi"), "Rotation matrix of a rotation vector (rad).");
  m.def("LogSo3", &LogSo3, py::arg("R"), "Rotation vector (rad, |phi| <= pi) of a rotation.");
  m.def(
      "ExpSe3", [](const Vector6d& xi) { return ToMatrix(ExpSe3(xi)); }, py::arg("xi"),
      "4x4 pose of a tangent vector xi = [rho (m); phi (rad)].");
  m.def(
      "LogSe3", [](const Eigen::Matrix4d& T) { return LogSe3(PoseFromMatrix(T)); }, py::arg("T"),
      "Tangent vector [rho; phi] of a 4x4 pose.");
  m.def(
      "Interpolate",
      [](const Eigen::Matrix4d& A, const Eigen::Matrix4d& B, double s) {
        return ToMatrix(Interpolate(PoseFromMatrix(A), PoseFromMatrix(B), s));
      },
      py::arg("A"), py::arg("B"), py::arg("s"), "A * Exp(s * Log(A^-1 B)): s = 0 gives A, 1 B.");
  m.def(
      "Inverse", [](const Eigen::Matrix4d& T) { return ToMatrix(Inverse(PoseFromMatrix(T))); },
      py::arg("T"), "Inverse of a rigid transform.");
  m.def(
      "Adjoint", [](const Eigen::Matrix4d& T) { return Adjoint(PoseFromMatrix(T)); }, py::arg("T"),
      "6x6 adjoint: T Exp(xi) = Exp(Adjoint(T) xi) T.");
  m.def(
      "LinkPosition",
      [](const Eigen::VectorXd& theta, const Eigen::VectorXd& tau, const Eigen::VectorXd& K) {
        MOCOMP_THROW_UNLESS(theta.size() == tau.size() && tau.size() == K.size(),
                            "theta, tau and stiffness need the same size");
        MOCOMP_THROW_UNLESS((K.array() > 0).all(), "stiffness must be positive");
        return Eigen::VectorXd(theta - tau.cwiseQuotient(K));
      },
      py::arg("theta"), py::arg("tau"), py::arg("stiffness"),
      "Link-side joint position q = theta - K^-1 tau (rad), paper eq. (8).");

  m.def(
      "FitPointSet",
      [](const Eigen::MatrixXd& O_p_markers, const Eigen::VectorXi& indices,
         const Eigen::MatrixXd& W_p) {
        MarkerBody body{RowsToVectors(O_p_markers, "O_p_markers")};
        const std::vector<Eigen::Vector3d> W_p_rows = RowsToVectors(W_p, "W_p");
        MOCOMP_THROW_UNLESS(static_cast<size_t>(indices.size()) == W_p_rows.size(),
                            "FitPointSet: one index per observed position expected, got "
                                << indices.size() << " and " << W_p_rows.size());
        std::vector<MarkerObservation> obs(W_p_rows.size());
        for (size_t i = 0; i < obs.size(); ++i) {
          obs[i].marker = indices(static_cast<Eigen::Index>(i));
          obs[i].W_p = W_p_rows[i];
        }
        const PointSetFitResult fit =
            FitPointSet(body, obs.data(), static_cast<int>(obs.size()));
        py::dict out;
        out["ok"] = fit.ok;
        out["num_used"] = fit.num_used;
        out["rms_residual_m"] = fit.rms_residual_m;
        out["W_T_body"] = ToMatrix(fit.W_T_body);
        return out;
      },
      py::arg("O_p_markers"), py::arg("indices"), py::arg("W_p"),
      "Least-squares rigid fit (Kabsch/Horn) of a body's marker geometry (N x 3, m, in its own "
      "frame) to observed positions W_p (M x 3, m, in W) of its markers `indices` (M): a dict "
      "with ok (3 or more usable, non-collinear markers), num_used, rms_residual_m and W_T_body "
      "(4 x 4). Indices out of range and non-finite positions are skipped.");

  py::class_<DhJoint>(m, "DhJoint", "One joint: DH = Rz(q + theta_offset) Tz(d) Tx(a) Rx(alpha).")
      .def(py::init<>())
      .def(py::init([](double a_m, double alpha_rad, double d_m, double theta_offset_rad,
                       double q_min_rad, double q_max_rad) {
             return DhJoint{a_m, alpha_rad, d_m, theta_offset_rad, q_min_rad, q_max_rad};
           }),
           py::arg("a_m") = 0.0, py::arg("alpha_rad") = 0.0, py::arg("d_m") = 0.0,
           py::arg("theta_offset_rad") = 0.0, py::arg("q_min_rad") = -M_PI,
           py::arg("q_max_rad") = M_PI)
      .def_readwrite("a_m", &DhJoint::a_m)
      .def_readwrite("alpha_rad", &DhJoint::alpha_rad)
      .def_readwrite("d_m", &DhJoint::d_m)
      .def_readwrite("theta_offset_rad", &DhJoint::theta_offset_rad)
      .def_readwrite("q_min_rad", &DhJoint::q_min_rad)
      .def_readwrite("q_max_rad", &DhJoint::q_max_rad);

  py::class_<SerialChain>(m, "SerialChain", "Forward kinematics Bk_T_H(q) of a revolute chain.")
      .def(py::init<std::vector<DhJoint>>(), py::arg("joints"))
      .def("num_joints", &SerialChain::num_joints, "Number of joints n.")
      .def(
          "ForwardKinematics",
          [](const SerialChain& c, const Eigen::VectorXd& q) {
            return ToMatrix(c.ForwardKinematics(ToJoints(q, c.num_joints())));
          },
          py::arg("q"), "4x4 pose Bk_T_H of the hand for joint angles q (rad).")
      .def(
          "GeometricJacobian",
          [](const SerialChain& c, const Eigen::VectorXd& q) {
            Jacobian J;
            c.GeometricJacobian(ToJoints(q, c.num_joints()), &J);
            return Eigen::MatrixXd(J);
          },
          py::arg("q"), "6 x n Jacobian [v; w] at the origin of H, in Bk.");

  DefOptions(py::class_<OtsStream>(
                 m, "OtsStream",
                 "The tracker's frames as they arrive: rate, latency and the quality below "
                 "which a marker is not used; the part of core.OtsSetup that the simulator's "
                 "stereo rig (sim.StereoOtsOptions) shares."))
      .def(py::init<>())
      .def_readwrite("rate_hz", &OtsStream::rate_hz, "nominal frame rate (Hz)")
      .def_readwrite("latency_s", &OtsStream::latency_s,
                     "a frame received at t_rx was taken at t_rx - latency_s (either sign)")
      .def_readwrite("quality_min", &OtsStream::quality_min,
                     "markers below this quality are not used")
      .def("CaptureTime", &OtsStream::CaptureTime, py::arg("t_rx_s"),
           "the physical time (s) of a frame received at t_rx_s")
      .def("ReceiveTime", &OtsStream::ReceiveTime, py::arg("t_capture_s"),
           "the receive time (s) of a frame taken at t_capture_s");

  DefOptions(py::class_<OtsSetup, OtsStream>(
                 m, "OtsSetup",
                 "The optical tracking system as the estimators see it (a session's `ots:` "
                 "section): its stream (core.OtsStream) and marker noise, held whole by "
                 "OtsImuEkfOptions.ots, DisplacementObserverOptions.ots and "
                 "calib.CalibrationSession.ots."))
      .def(py::init<>())
      .def_readwrite("noise_lateral_m", &OtsSetup::noise_lateral_m,
                     "1 sigma per marker across the line of sight (m)")
      .def_readwrite("noise_along_m", &OtsSetup::noise_along_m,
                     "1 sigma per marker along the line of sight (m)")
      .def_property(
          "W_cameras", [](const OtsSetup& o) { return VectorsToArray(o.W_cameras); },
          [](OtsSetup& o, const Eigen::MatrixXd& a) {
            o.W_cameras = RowsToVectors(a, "W_cameras");
          },
          "camera centres in W (K x 3, m); empty: noise_along_m in every direction");

  DefOptions(py::class_<ImuSetup>(
                 m, "ImuSetup",
                 "The IMU as the estimators see it (a session's `imu:` section), held whole by "
                 "OtsImuEkfOptions.imu; sim.ImuModelOptions derives from it."))
      .def(py::init<>())
      .def_readwrite("rate_hz", &ImuSetup::rate_hz, "Hz")
      .def_readwrite("gyro_noise_density", &ImuSetup::gyro_noise_density, "rad/s/sqrt(Hz)")
      .def_readwrite("accel_noise_density", &ImuSetup::accel_noise_density, "m/s^2/sqrt(Hz)")
      .def_readwrite("gyro_bias_walk", &ImuSetup::gyro_bias_walk, "rad/s^2/sqrt(Hz)")
      .def_readwrite("accel_bias_walk", &ImuSetup::accel_bias_walk, "m/s^3/sqrt(Hz)");

  py::class_<DisplacementObserverOptions>(
      m, "DisplacementObserverOptions",
      "The displacement observer (paper eq. 10-12): its low-pass cutoff at rest (Hz), the rise "
      "with the hand's speed (Hz per m/s) and its bound, the low-pass's poles (1: the paper's, "
      "2: no velocity step at a frame), the OTS it matches (ots: core.OtsSetup).")
      .def(py::init<>())
      .def_readwrite("cutoff_hz", &DisplacementObserverOptions::cutoff_hz)
      .def_readwrite("speed_gain_hz_per_mps", &DisplacementObserverOptions::speed_gain_hz_per_mps)
      .def_readwrite("max_cutoff_hz", &DisplacementObserverOptions::max_cutoff_hz)
      .def_readwrite("lowpass_poles", &DisplacementObserverOptions::lowpass_poles)
      .def_readwrite("ots", &DisplacementObserverOptions::ots,
                     "the OTS that sees the robot (its latency_s, >= 0, is matched)")
      .def_readwrite("history_s", &DisplacementObserverOptions::history_s)
      .def_readwrite("robot_rate_hz", &DisplacementObserverOptions::robot_rate_hz);

  py::class_<DisplacementObserver>(
      m, "DisplacementObserver",
      "Paper III: the displacement observer. The OTS sees the robot's marker body M; against the "
      "nominal kinematics at the physical time of the frame this observes the base "
      "displacement B_T_Bk (eq. 10), low-passes it (eq. 11) and corrects the IK's hand target "
      "(eq. 12).")
      .def(py::init([](const SerialChain& nominal, const Eigen::Matrix4d& W_T_B,
                       const Eigen::Matrix4d& H_T_M, const DisplacementObserverOptions& o) {
             return DisplacementObserver(nominal, PoseFromMatrix(W_T_B), PoseFromMatrix(H_T_M), o);
           }),
           py::arg("nominal"), py::arg("W_T_B"), py::arg("H_T_M"), py::arg("options"))
      .def(
          "AddRobotState",
          [](DisplacementObserver& d, double t_s, const Eigen::VectorXd& q) {
            MOCOMP_THROW_UNLESS(q.size() <= JointVector::MaxRowsAtCompileTime, "too many joints");
            return d.AddRobotState(t_s, JointVector(q));
          },
          py::arg("t_s"), py::arg("q"), "Records the link-side joint positions q (rad) at t_s.")
      .def(
          "AddMarkerFrame",
          [](DisplacementObserver& d, double t_rx_s, const Eigen::Matrix4d& W_T_M) {
            switch (d.AddMarkerFrame(t_rx_s, PoseFromMatrix(W_T_M))) {
              case ObservationResult::kAccepted:
                return "accepted";
              case ObservationResult::kNotFinite:
                return "not_finite";
              case ObservationResult::kOutsideHistory:
                return "outside_history";
              case ObservationResult::kImplausibleJump:
                return "implausible_jump";
            }
            return "unknown";
          },
          py::arg("t_rx_s"), py::arg("W_T_M"),
          "An OTS frame of the robot's marker body (received at t_rx_s): 'accepted', "
          "'not_finite', 'outside_history' or 'implausible_jump'.")
      .def("Step", &DisplacementObserver::Step, py::arg("t_s"), py::arg("dt_s"),
           "Advances the low-pass by dt_s at t_s (once per robot cycle).")
      .def_property_readonly(
          "B_T_Bk", [](const DisplacementObserver& d) { return ToMatrix(d.B_T_Bk()); },
          "the filtered correction (eq. 11), 4 x 4")
      .def(
          "HandTarget",
          [](const DisplacementObserver& d, const Eigen::Matrix4d& W_T_M_des) {
            return ToMatrix(d.HandTarget(PoseFromMatrix(W_T_M_des)));
          },
          py::arg("W_T_M_des"), "Eq. (12): the hand pose Bk_T_H_des for the IK.")
      .def_property_readonly("current_cutoff_hz", &DisplacementObserver::current_cutoff_hz);

  py::class_<DifferentialIkOptions>(m, "DifferentialIkOptions",
                                    "Damped least-squares IK: damping, gains and limits.")
      .def(py::init<>());
  py::class_<DifferentialIk>(
      m, "DifferentialIk",
      "Damped least-squares differential IK, one step per control cycle, with a null-space "
      "posture task and joint limits.")
      .def(py::init<SerialChain, const DifferentialIkOptions&>(), py::arg("chain"),
           py::arg("options") = DifferentialIkOptions())
      .def(
          "Reset",
          [](DifferentialIk& ik, const Eigen::VectorXd& q) {
            ik.Reset(ToJoints(q, ik.chain().num_joints()));
          },
          py::arg("q"), "Restarts from q (rad) at rest.")
      .def(
          "Step",
          [](DifferentialIk& ik, const Eigen::Matrix4d& Bk_T_H_des,
             const Eigen::VectorXd& q_posture, double dt_s) {
            const DifferentialIkStatus st = ik.Step(
                PoseFromMatrix(Bk_T_H_des), ToJoints(q_posture, ik.chain().num_joints()), dt_s);
            py::dict d;
            d["position_error_m"] = st.position_error_m;
            d["rotation_error_rad"] = st.rotation_error_rad;
            d["min_singular_value"] = st.min_singular_value;
            d["speed_limited"] = st.speed_limited;
            d["joint_limited"] = st.joint_limited;
            return d;
          },
          py::arg("Bk_T_H_des"), py::arg("q_posture"), py::arg("dt_s"),
          "One cycle towards the hand pose; returns the step's status (errors before the step).")
      .def_property_readonly(
          "q", [](const DifferentialIk& ik) { return Eigen::VectorXd(ik.q()); },
          "commanded joint positions (rad)");

  py::class_<MotionPredictor>(
      m, "MotionPredictor",
      "A moving point predicted horizon_s ahead from its samples so far (respiratory motion; "
      "causal: each prediction from the samples up to its time). Methods: hold, "
      "constant-velocity, nlms, rls, blend (RLS and hold weighted by their recent errors), analog "
      "(the method of analogues: the displacement that followed the most similar past states), "
      "rls-analog (the mean of RLS and the analogues).")
      .def(
          py::init([](const std::string& method, double horizon_s, int order, bool rls_cross_axis) {
            MotionPredictorOptions o;
            MOCOMP_THROW_UNLESS(
                ParsePredictionMethod(method, &o.method),
                "unknown method '" << method << "' (" << PredictionMethodNames() << ")");
            o.horizon_s = horizon_s;
            o.order = order;
            o.rls_cross_axis = rls_cross_axis;
            return MotionPredictor(o);
          }),
          py::arg("method") = "blend", py::arg("horizon_s") = 0.1,
          py::arg("order") = MotionPredictorOptions().order,
          py::arg("rls_cross_axis") = MotionPredictorOptions().rls_cross_axis,
          "rls_cross_axis: RLS (and the blend's) regress each axis on the steps of all three "
          "axes (False: on its own only).")
      .def(
          "Add",
          [](MotionPredictor& self, double t_s, const Eigen::Vector3d& W_p_m,
             std::optional<Eigen::Vector3d> W_alternative_m) {
            return self.Add(t_s, W_p_m, W_alternative_m ? &*W_alternative_m : nullptr);
          },
          py::arg("t_s"), py::arg("W_p_m"), py::arg("W_alternative_m") = std::nullopt,
          "Takes a sample (s, m); False for a non-finite one or one not later than the last. "
          "W_alternative_m: another predictor's position for t_s + horizon_s, which 'blend' "
          "weighs RLS against instead of holding.")
      .def("Predict", &MotionPredictor::Predict,
           "The position (m) predicted for the newest sample's time + horizon_s.")
      .def(
          "PredictTrace",
          [](MotionPredictor& self, const Eigen::VectorXd& t_s, const Eigen::MatrixXd& p_m) {
            MOCOMP_THROW_UNLESS(p_m.cols() == 3 && p_m.rows() == t_s.size(),
                                "PredictTrace: t_s (N) and p_m (N x 3) expected");
            Eigen::MatrixXd out(p_m.rows(), 3);
            for (Eigen::Index k = 0; k < p_m.rows(); ++k) {
              self.Add(t_s[k], p_m.row(k).transpose());
              out.row(k) = self.Predict().transpose();
            }
            return out;
          },
          py::arg("t_s"), py::arg("p_m"),
          "Feeds the samples in order; row k is the prediction for t_s[k] + horizon_s from the "
          "samples up to k (a refused sample repeats the previous prediction).")
      .def_property_readonly("samples", &MotionPredictor::samples, "samples taken");
}

}  // namespace mocomp::bindings
