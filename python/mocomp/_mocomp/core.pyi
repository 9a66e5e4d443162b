"""
mocomp::core (Eigen only, real-time code)
"""
from __future__ import annotations
import numpy
import typing
__all__: list[str] = ['AdaptiveVelocityFilter', 'AdaptiveVelocityFilterOptions', 'Adjoint', 'ChiSquareQuantile', 'DhJoint', 'DifferentialIk', 'DifferentialIkOptions', 'DisplacementObserver', 'DisplacementObserverOptions', 'EkfState', 'EvaluateTracking', 'ExpSe3', 'ExpSo3', 'FitPointSet', 'Hat', 'ImuSetup', 'Interpolate', 'Inverse', 'LinkPosition', 'LogSe3', 'LogSo3', 'MotionCompensator', 'MotionCompensatorOptions', 'MotionPredictor', 'OtsImuEkf', 'OtsImuEkfOptions', 'OtsSetup', 'OtsStream', 'PoseTrajectory', 'ReplayTracking', 'ScoreByHiddenMarkers', 'ScoreByOcclusionWindows', 'SerialChain', 'TargetEstimate', 'TargetEstimateFromEkf', 'TrackingEstimate', 'TrackingSession']
class DhJoint:
    """
    One joint: DH = Rz(q + theta_offset) Tz(d) Tx(a) Rx(alpha).
    """
    a_m: float
    alpha_rad: float
    d_m: float
    q_max_rad: float
    q_min_rad: float
    theta_offset_rad: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, a_m: float = 0.0, alpha_rad: float = 0.0, d_m: float = 0.0, theta_offset_rad: float = 0.0, q_min_rad: float = -3.141592653589793, q_max_rad: float = 3.141592653589793) -> None:
        ...
class SerialChain:
    """
    Forward kinematics Bk_T_H(q) of a revolute chain.
    """
    def ForwardKinematics(self, q: numpy.ndarray) -> numpy.ndarray:
        """
        4x4 pose Bk_T_H of the hand for joint angles q (rad).
        """
    def GeometricJacobian(self, q: numpy.ndarray) -> numpy.ndarray:
        """
        6 x n Jacobian [v; w] at the origin of H, in Bk.
        """
    def __init__(self, joints: list[DhJoint]) -> None:
        ...
    def num_joints(self) -> int:
        """
        Number of joints n.
        """
class OtsStream:
    """
    The tracker's frames as they arrive: rate, latency and the quality below which a marker is not used; the part of core.OtsSetup that the simulator's stereo rig (sim.StereoOtsOptions) shares.
    """
    def CaptureTime(self, t_rx_s: float) -> float:
        """
        the physical time (s) of a frame received at t_rx_s
        """
    def IsValid(self) -> tuple:
        """
        (ok, why)
        """
    def ReceiveTime(self, t_capture_s: float) -> float:
        """
        the receive time (s) of a frame taken at t_capture_s
        """
    def __copy__(self) -> OtsStream:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> OtsStream:
        """
        A copy.
        """
    def __init__(self) -> None:
        ...
    @property
    def latency_s(self) -> float:
        """
        a frame received at t_rx was taken at t_rx - latency_s (either sign)
        """
    @latency_s.setter
    def latency_s(self, arg0: float) -> None:
        ...
    @property
    def quality_min(self) -> float:
        """
        markers below this quality are not used
        """
    @quality_min.setter
    def quality_min(self, arg0: float) -> None:
        ...
    @property
    def rate_hz(self) -> float:
        """
        nominal frame rate (Hz)
        """
    @rate_hz.setter
    def rate_hz(self, arg0: float) -> None:
        ...
class OtsSetup(OtsStream):
    """
    The optical tracking system as the estimators see it (a session's `ots:` section): its stream (core.OtsStream) and marker noise, held whole by OtsImuEkfOptions.ots, DisplacementObserverOptions.ots and calib.CalibrationSession.ots.
    """
    def IsValid(self) -> tuple:
        """
        (ok, why)
        """
    def __copy__(self) -> OtsSetup:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> OtsSetup:
        """
        A copy.
        """
    def __init__(self) -> None:
        ...
    @property
    def W_cameras(self) -> numpy.ndarray:
        """
        camera centres in W (K x 3, m); empty: noise_along_m in every direction
        """
    @W_cameras.setter
    def W_cameras(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def noise_along_m(self) -> float:
        """
        1 sigma per marker along the line of sight (m)
        """
    @noise_along_m.setter
    def noise_along_m(self, arg0: float) -> None:
        ...
    @property
    def noise_lateral_m(self) -> float:
        """
        1 sigma per marker across the line of sight (m)
        """
    @noise_lateral_m.setter
    def noise_lateral_m(self, arg0: float) -> None:
        ...
class ImuSetup:
    """
    The IMU as the estimators see it (a session's `imu:` section), held whole by OtsImuEkfOptions.imu; sim.ImuModelOptions derives from it.
    """
    def IsValid(self) -> tuple:
        """
        (ok, why)
        """
    def __copy__(self) -> ImuSetup:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> ImuSetup:
        """
        A copy.
        """
    def __init__(self) -> None:
        ...
    @property
    def accel_bias_walk(self) -> float:
        """
        m/s^3/sqrt(Hz)
        """
    @accel_bias_walk.setter
    def accel_bias_walk(self, arg0: float) -> None:
        ...
    @property
    def accel_noise_density(self) -> float:
        """
        m/s^2/sqrt(Hz)
        """
    @accel_noise_density.setter
    def accel_noise_density(self, arg0: float) -> None:
        ...
    @property
    def gyro_bias_walk(self) -> float:
        """
        rad/s^2/sqrt(Hz)
        """
    @gyro_bias_walk.setter
    def gyro_bias_walk(self, arg0: float) -> None:
        ...
    @property
    def gyro_noise_density(self) -> float:
        """
        rad/s/sqrt(Hz)
        """
    @gyro_noise_density.setter
    def gyro_noise_density(self, arg0: float) -> None:
        ...
    @property
    def rate_hz(self) -> float:
        """
        Hz
        """
    @rate_hz.setter
    def rate_hz(self, arg0: float) -> None:
        ...
class DisplacementObserverOptions:
    """
    The displacement observer (paper eq. 10-12): its low-pass cutoff at rest (Hz), the rise with the hand's speed (Hz per m/s) and its bound, the low-pass's poles (1: the paper's, 2: no velocity step at a frame), the OTS it matches (ots: core.OtsSetup).
    """
    cutoff_hz: float
    history_s: float
    lowpass_poles: int
    max_cutoff_hz: float
    robot_rate_hz: float
    speed_gain_hz_per_mps: float
    def __init__(self) -> None:
        ...
    @property
    def ots(self) -> OtsSetup:
        """
        the OTS that sees the robot (its latency_s, >= 0, is matched)
        """
    @ots.setter
    def ots(self, arg0: OtsSetup) -> None:
        ...
class DisplacementObserver:
    """
    Paper III: the displacement observer. The OTS sees the robot's marker body M; against the nominal kinematics at the physical time of the frame this observes the base displacement B_T_Bk (eq. 10), low-passes it (eq. 11) and corrects the IK's hand target (eq. 12).
    """
    def AddMarkerFrame(self, t_rx_s: float, W_T_M: numpy.ndarray) -> str:
        """
        An OTS frame of the robot's marker body (received at t_rx_s): 'accepted', 'not_finite', 'outside_history' or 'implausible_jump'.
        """
    def AddRobotState(self, t_s: float, q: numpy.ndarray) -> bool:
        """
        Records the link-side joint positions q (rad) at t_s.
        """
    def HandTarget(self, W_T_M_des: numpy.ndarray) -> numpy.ndarray:
        """
        Eq. (12): the hand pose Bk_T_H_des for the IK.
        """
    def Step(self, t_s: float, dt_s: float) -> None:
        """
        Advances the low-pass by dt_s at t_s (once per robot cycle).
        """
    def __init__(self, nominal: SerialChain, W_T_B: numpy.ndarray, H_T_M: numpy.ndarray, options: DisplacementObserverOptions) -> None:
        ...
    @property
    def B_T_Bk(self) -> numpy.ndarray:
        """
        the filtered correction (eq. 11), 4 x 4
        """
    @property
    def current_cutoff_hz(self) -> float:
        ...
class DifferentialIkOptions:
    """
    Damped least-squares IK: damping, gains and limits.
    """
    def __init__(self) -> None:
        ...
class DifferentialIk:
    """
    Damped least-squares differential IK, one step per control cycle, with a null-space posture task and joint limits.
    """
    def Reset(self, q: numpy.ndarray) -> None:
        """
        Restarts from q (rad) at rest.
        """
    def Step(self, Bk_T_H_des: numpy.ndarray, q_posture: numpy.ndarray, dt_s: float) -> dict:
        """
        One cycle towards the hand pose; returns the step's status (errors before the step).
        """
    def __init__(self, chain: SerialChain, options: DifferentialIkOptions = ...) -> None:
        ...
    @property
    def q(self) -> numpy.ndarray:
        """
        commanded joint positions (rad)
        """
class MotionPredictor:
    """
    A moving point predicted horizon_s ahead from its samples so far (respiratory motion; causal: each prediction from the samples up to its time). Methods: hold, constant-velocity, nlms, rls, blend (RLS and hold weighted by their recent errors), analog (the method of analogues: the displacement that followed the most similar past states), rls-analog (the mean of RLS and the analogues).
    """
    def Add(self, t_s: float, W_p_m: numpy.ndarray, W_alternative_m: numpy.ndarray | None = None) -> bool:
        """
        Takes a sample (s, m); False for a non-finite one or one not later than the last. W_alternative_m: another predictor's position for t_s + horizon_s, which 'blend' weighs RLS against instead of holding.
        """
    def Predict(self) -> numpy.ndarray:
        """
        The position (m) predicted for the newest sample's time + horizon_s.
        """
    def PredictTrace(self, t_s: numpy.ndarray, p_m: numpy.ndarray) -> numpy.ndarray:
        """
        Feeds the samples in order; row k is the prediction for t_s[k] + horizon_s from the samples up to k (a refused sample repeats the previous prediction).
        """
    def __init__(self, method: str = 'blend', horizon_s: float = 0.1, order: int = 12, rls_cross_axis: bool = True) -> None:
        """
        rls_cross_axis: RLS (and the blend's) regress each axis on the steps of all three axes (False: on its own only).
        """
    @property
    def samples(self) -> int:
        """
        samples taken
        """
class OtsImuEkfOptions:
    """
    Setup of the OTS/IMU EKF (config.yaml of a session): IMU noise, OTS latency and noise, gate, marker geometry in O, O_T_U, W_g.
    """
    buffer_s: float
    gate_chi2: float
    init_sigma_a_mps2: float
    init_sigma_ba_mps2: float
    init_sigma_bw_radps: float
    init_sigma_j_mps3: float
    init_sigma_p_m: float
    init_sigma_theta_rad: float
    init_sigma_v_mps: float
    def IsValid(self) -> tuple:
        """
        (ok, why)
        """
    def __copy__(self) -> OtsImuEkfOptions:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> OtsImuEkfOptions:
        """
        A copy.
        """
    def __init__(self) -> None:
        ...
    @property
    def O_T_U(self) -> numpy.ndarray:
        """
        pose of the IMU frame U on the target O (4 x 4)
        """
    @O_T_U.setter
    def O_T_U(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def W_g(self) -> numpy.ndarray:
        """
        gravity in the OTS world W (m/s^2)
        """
    @W_g.setter
    def W_g(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def acceleration_model(self) -> str:
        """
        'imu-input' (the paper: the accelerometer drives the prediction), 'acceleration-state' (the accelerometer measures an acceleration state with a white-jerk prior) or 'jerk-state' (the same with a jerk state and a white-snap prior)
        """
    @acceleration_model.setter
    def acceleration_model(self, arg1: str) -> None:
        ...
    @property
    def bank_coast_after_s(self) -> float:
        """
        a bank's output is its first prior alone once no frame has been fused for this long (s; 0: the mixture throughout)
        """
    @bank_coast_after_s.setter
    def bank_coast_after_s(self, arg0: float) -> None:
        ...
    @property
    def bank_switch_probability(self) -> float:
        """
        the probability per frame that the motion changes to another prior
        """
    @bank_switch_probability.setter
    def bank_switch_probability(self, arg0: float) -> None:
        ...
    @property
    def imu(self) -> ImuSetup:
        """
        the IMU: rate, noise densities, bias walks (core.ImuSetup)
        """
    @imu.setter
    def imu(self, arg0: ImuSetup) -> None:
        ...
    @property
    def jerk_density(self) -> float:
        """
        the acceleration state's white-jerk prior (m/s^3/sqrt(Hz))
        """
    @jerk_density.setter
    def jerk_density(self, arg0: float) -> None:
        ...
    @property
    def max_covariance_inflation(self) -> float:
        """
        largest factor by which the motion states' covariance is inflated so that a frame most of whose markers lie outside the gate can be fused (1: never)
        """
    @max_covariance_inflation.setter
    def max_covariance_inflation(self, arg0: float) -> None:
        ...
    @property
    def motion_bank(self) -> list[str]:
        """
        a bank of motion priors run side by side and weighed online instead of the one model ([] : the one model), e.g. ['imu-input', 'acceleration-state:30']
        """
    @motion_bank.setter
    def motion_bank(self, arg1: list[str]) -> None:
        ...
    @property
    def ots(self) -> OtsSetup:
        """
        the OTS: rate, latency, noise, quality threshold, cameras (core.OtsSetup)
        """
    @ots.setter
    def ots(self, arg0: OtsSetup) -> None:
        ...
    @property
    def process_noise_max_scale(self) -> float:
        """
        the largest factor on the process noise's covariance
        """
    @process_noise_max_scale.setter
    def process_noise_max_scale(self, arg1: float) -> None:
        ...
    @property
    def process_noise_nis_deadband(self) -> float:
        """
        the NIS per degree of freedom above 1 that leaves the process noise's scale as it is
        """
    @process_noise_nis_deadband.setter
    def process_noise_nis_deadband(self, arg1: float) -> None:
        ...
    @property
    def process_noise_time_constant_s(self) -> float:
        """
        how fast the process noise's scale follows the frames' NIS (s; 0: no adaptation)
        """
    @process_noise_time_constant_s.setter
    def process_noise_time_constant_s(self, arg1: float) -> None:
        ...
    @property
    def reacquire_after_frames(self) -> int:
        """
        frames in a row with all of their 3+ markers gated after which the filter starts again from the frame (0: never)
        """
    @reacquire_after_frames.setter
    def reacquire_after_frames(self, arg0: int) -> None:
        ...
    @property
    def snap_density(self) -> float:
        """
        the jerk state's white-snap prior (m/s^4/sqrt(Hz))
        """
    @snap_density.setter
    def snap_density(self, arg0: float) -> None:
        ...
    @property
    def target_markers(self) -> numpy.ndarray:
        """
        marker geometry of the target in O (N x 3, m)
        """
    @target_markers.setter
    def target_markers(self, arg1: numpy.ndarray) -> None:
        ...
class EkfState:
    """
    State of paper eq. (13): pose and velocity of U in W, IMU biases in U, and the acceleration of U in W.
    """
    def __init__(self) -> None:
        ...
    @property
    def U_b_a(self) -> numpy.ndarray:
        """
        accelerometer bias (m/s^2)
        """
    @U_b_a.setter
    def U_b_a(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def U_b_w(self) -> numpy.ndarray:
        """
        gyro bias (rad/s)
        """
    @U_b_w.setter
    def U_b_w(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def W_R_U(self) -> numpy.ndarray:
        """
        rotation of U in W (3 x 3)
        """
    @W_R_U.setter
    def W_R_U(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def W_T_U(self) -> numpy.ndarray:
        """
        4 x 4 pose of U in W
        """
    @property
    def W_a_U(self) -> numpy.ndarray:
        """
        acceleration without gravity (m/s^2)
        """
    @W_a_U.setter
    def W_a_U(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def W_j_U(self) -> numpy.ndarray:
        """
        jerk (m/s^3)
        """
    @W_j_U.setter
    def W_j_U(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def W_p_U(self) -> numpy.ndarray:
        """
        m
        """
    @W_p_U.setter
    def W_p_U(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def W_v_U(self) -> numpy.ndarray:
        """
        m/s
        """
    @W_v_U.setter
    def W_v_U(self, arg0: numpy.ndarray) -> None:
        ...
class TrackingSession:
    """
    A target-tracking session in memory (what a session folder holds). imu: N x 7 [t_s, wx, wy, wz (rad/s), ax, ay, az (m/s^2)] in U; ots: M x 6 rows [t_rx_s, marker, x, y, z (m, in W), quality], consecutive rows with the same receive time form a frame; truth_t_s (K) and truth_W_T_O (K x 4 x 4) from a simulator, empty for real data.
    """
    imu: numpy.ndarray
    ots: numpy.ndarray
    truth_W_T_O: numpy.ndarray
    truth_t_s: numpy.ndarray
    def __copy__(self) -> TrackingSession:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> TrackingSession:
        """
        A copy.
        """
    def __init__(self) -> None:
        ...
    @property
    def filter(self) -> OtsImuEkfOptions:
        """
        the filter setup; a reference into the session (copy.copy it to vary it)
        """
    @filter.setter
    def filter(self, arg0: OtsImuEkfOptions) -> None:
        ...
    @property
    def num_frames(self) -> int:
        ...
class TrackingEstimate:
    """
    An estimate at every output time: t_s (N), W_T_O (N x 4 x 4), W_v_U, U_b_a, U_b_w (N x 3), P_pose (N x 6 x 6, covariance of [dp, dtheta] of U), nis (K x 3: t_s, nis, dof), counters (dict).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    @property
    def P_pose(self) -> numpy.ndarray:
        ...
    @property
    def U_b_a(self) -> numpy.ndarray:
        ...
    @property
    def U_b_w(self) -> numpy.ndarray:
        ...
    @property
    def W_T_O(self) -> numpy.ndarray:
        ...
    @property
    def W_v_U(self) -> numpy.ndarray:
        ...
    @property
    def counters(self) -> dict:
        ...
    @property
    def mode(self) -> str:
        ...
    @property
    def nis(self) -> numpy.ndarray:
        ...
    @property
    def t_s(self) -> numpy.ndarray:
        ...
class OtsImuEkf:
    """
    The tightly coupled OTS/IMU error-state EKF of paper IV, step by step. Bad input is counted (counters), never raised.
    """
    def AddImu(self, t_s: float, U_w: numpy.ndarray, U_a: numpy.ndarray) -> bool:
        """
        Predicts to the sample (angular rate rad/s, specific force m/s^2, in U). False when rejected (NaN, time not increasing).
        """
    def AddOtsFrame(self, t_rx_s: float, W_p: numpy.ndarray, marker: list[int], quality: list[float] = []) -> str:
        """
        Fuses a frame received at t_rx_s: marker positions W_p (K x 3, m, in W), their indices in the target's geometry, optional qualities. Returns what became of it: 'fused', 'initialised', 'no_usable_marker', 'waiting_for_init', 'too_old', 'out_of_order', 'pending' or 'not_finite'.
        """
    def __init__(self, options: OtsImuEkfOptions) -> None:
        ...
    @property
    def W_T_O(self) -> numpy.ndarray:
        """
        latency-compensated target pose at time_s (4 x 4)
        """
    @property
    def bank_weights(self) -> list[float]:
        """
        the weight of each prior of motion_bank after the last frame ([] without a bank)
        """
    @property
    def counters(self) -> dict:
        ...
    @property
    def covariance(self) -> numpy.ndarray:
        """
        21 x 21, error state [dp, dtheta, dv, db_a, db_w, da, dj]; the rows of the states a model does not estimate (da and dj with the paper's model, dj with the acceleration state) are zero
        """
    @property
    def initialised(self) -> bool:
        ...
    @property
    def last_nis(self) -> float:
        ...
    @property
    def last_nis_dof(self) -> int:
        ...
    @property
    def marker_noise_scale_along(self) -> float:
        """
        the same along the line of sight (without camera centres the two are one factor on the whole)
        """
    @property
    def marker_noise_scale_lateral(self) -> float:
        """
        the factor on the markers' noise variance across the line of sight, from the residuals of each frame's own rigid fit (1 with process_noise_time_constant_s 0)
        """
    @property
    def process_noise_scale(self) -> float:
        """
        the factor on the process noise's covariance (1 with process_noise_time_constant_s 0)
        """
    @property
    def state(self) -> EkfState:
        ...
    @property
    def time_s(self) -> float:
        ...
class TargetEstimate:
    """
    The latency-compensated target estimate the compensator follows.
    """
    W_T_O: numpy.ndarray
    age_s: float
    initialised: bool
    sigma_p_m: float
    time_since_frame_s: float
    def __init__(self) -> None:
        ...
    @property
    def W_p_O_at_frame(self) -> numpy.ndarray:
        """
        O's origin at the newest fused frame's capture time (m, in W)
        """
    @W_p_O_at_frame.setter
    def W_p_O_at_frame(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def W_v_O(self) -> numpy.ndarray:
        """
        m/s
        """
    @W_v_O.setter
    def W_v_O(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def W_w_O(self) -> numpy.ndarray:
        """
        rad/s, in W
        """
    @W_w_O.setter
    def W_w_O(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def frame_age_s(self) -> float:
        """
        how long before the estimate's time that frame was captured (s)
        """
    @frame_age_s.setter
    def frame_age_s(self, arg0: float) -> None:
        ...
    @property
    def frame_period_s(self) -> float:
        """
        1 / the OTS rate (s)
        """
    @frame_period_s.setter
    def frame_period_s(self, arg0: float) -> None:
        ...
class MotionCompensatorOptions:
    """
    The compensator: mode ('paper': 10 Hz command low-pass; 'predictive': two poles and a prediction across their delay and the arm's), cutoffs (Hz), arm delay (s), and whether 'predictive' predicts with the motion-adaptive velocity (AdaptiveVelocityFilter, times adaptive_velocity_gain) or the EKF's.
    """
    adaptive_velocity: bool
    adaptive_velocity_gain: float
    arm_delay_s: float
    command_cutoff_hz: float
    predictive_cutoff_hz: float
    respiratory_order: int
    respiratory_step_s: float
    def __init__(self) -> None:
        ...
    @property
    def mode(self) -> str:
        """
        'paper' or 'predictive'
        """
    @mode.setter
    def mode(self, arg1: str) -> None:
        ...
    @property
    def respiratory_prediction(self) -> bool:
        """
        'predictive': a respiratory model (RLS on the frames' positions) predicts the translation, weighed online against the velocity's prediction
        """
    @respiratory_prediction.setter
    def respiratory_prediction(self, arg0: bool) -> None:
        ...
    @property
    def velocity_noise_mps(self) -> float:
        """
        the prediction's velocity v is shrunk by |v|^2 / (|v|^2 + s^2) (m/s; 0: off)
        """
    @velocity_noise_mps.setter
    def velocity_noise_mps(self, arg0: float) -> None:
        ...
class MotionCompensator:
    """
    Paper V.B: target estimate -> commanded marker pose W_T_M through the virtual tool O_T_M_des, the command low-pass and the safety supervisor.
    """
    def Reset(self, W_T_M: numpy.ndarray) -> None:
        """
        Starts at rest with the robot's marker at W_T_M.
        """
    def Step(self, dt_s: float, target: TargetEstimate, O_T_M_des: numpy.ndarray) -> numpy.ndarray:
        """
        One robot cycle; returns the commanded W_T_M (4 x 4).
        """
    def __init__(self, options: MotionCompensatorOptions) -> None:
        ...
    @property
    def hold_reason(self) -> str:
        ...
    @property
    def holding(self) -> bool:
        ...
    @property
    def holds(self) -> int:
        ...
    @property
    def prediction_horizon_s(self) -> float:
        """
        How far ahead 'predictive' predicts the target (s); 0 for 'paper'. Pass a desired relative trajectory this far ahead.
        """
    @property
    def respiratory_weight(self) -> float:
        """
        the respiratory model's weight in the command's translation (0 without it, before it has learnt, or where the velocity predicts better)
        """
class PoseTrajectory:
    """
    A pose over time through waypoints (a desired relative pose O_T_M_des that moves), along the geodesic between them; the first pose before the first time, the last after the last.
    """
    def At(self, t_s: float) -> numpy.ndarray:
        """
        The pose (4 x 4) at t_s.
        """
    def __init__(self, t_s: list[float], poses: list[numpy.ndarray]) -> None:
        ...
class AdaptiveVelocityFilterOptions:
    """
    The observer bank's bandwidths (Hz, increasing), the scoring horizon and period (s) and the time constants of the scores and of the blend (s).
    """
    bandwidths_hz: list[float[6]]
    blend_time_constant_s: float
    score_fall_time_constant_s: float
    score_horizon_s: float
    score_period_s: float
    score_rise_time_constant_s: float
    def __init__(self) -> None:
        ...
class AdaptiveVelocityFilter:
    """
    The velocity of a moving point from its noisy position and velocity, with a bandwidth that follows the motion: third-order observers and the measured velocity, scored by their short predictions (what the predictive compensator predicts with).
    """
    def Reset(self, W_p_m: numpy.ndarray, W_v_mps: numpy.ndarray) -> None:
        """
        Restarts every observer at W_p_m (m) moving with W_v_mps and forgets the scores.
        """
    def Step(self, dt_s: float, W_p_m: numpy.ndarray, W_v_mps: numpy.ndarray) -> numpy.ndarray:
        """
        One step with the measured position (m) and velocity (m/s); returns the velocity.
        """
    def __init__(self, options: AdaptiveVelocityFilterOptions = ...) -> None:
        ...
    @property
    def scores(self) -> list[float[7]]:
        """
        Running mean squared prediction errors (m^2), per candidate.
        """
    @property
    def weights(self) -> list[float[7]]:
        """
        Blend weights of the observers (slowest first) and, last, of the measured velocity.
        """
def Adjoint(T: numpy.ndarray) -> numpy.ndarray:
    """
    6x6 adjoint: T Exp(xi) = Exp(Adjoint(T) xi) T.
    """
def ChiSquareQuantile(p: float, dof: int) -> float:
    """
    p-quantile of the chi-square distribution (Wilson-Hilferty).
    """
def EvaluateTracking(session: TrackingSession, estimate: TrackingEstimate, startup_s: float = 2.0) -> dict:
    """
    Errors of an estimate against the session's truth (mm, deg) by phase, lag_ms, NEES/NIS consistency; rms_along_mm / rms_across_mm: the position error along the line of sight from the cameras' centre and across it (per axis), NaN without camera centres. ValueError without truth.
    """
def ExpSe3(xi: numpy.ndarray) -> numpy.ndarray:
    """
    4x4 pose of a tangent vector xi = [rho (m); phi (rad)].
    """
def ExpSo3(phi: numpy.ndarray) -> numpy.ndarray:
    """
    Rotation matrix of a rotation vector (rad).
    """
def FitPointSet(O_p_markers: numpy.ndarray, indices: numpy.ndarray, W_p: numpy.ndarray) -> dict:
    """
    Least-squares rigid fit (Kabsch/Horn) of a body's marker geometry (N x 3, m, in its own frame) to observed positions W_p (M x 3, m, in W) of its markers `indices` (M): a dict with ok (3 or more usable, non-collinear markers), num_used, rms_residual_m and W_T_body (4 x 4). Indices out of range and non-finite positions are skipped.
    """
def Hat(w: numpy.ndarray) -> numpy.ndarray:
    """
    [w]x, the skew matrix with Hat(w) @ v = cross(w, v).
    """
def Interpolate(A: numpy.ndarray, B: numpy.ndarray, s: float) -> numpy.ndarray:
    """
    A * Exp(s * Log(A^-1 B)): s = 0 gives A, 1 B.
    """
def Inverse(T: numpy.ndarray) -> numpy.ndarray:
    """
    Inverse of a rigid transform.
    """
def LinkPosition(theta: numpy.ndarray, tau: numpy.ndarray, stiffness: numpy.ndarray) -> numpy.ndarray:
    """
    Link-side joint position q = theta - K^-1 tau (rad), paper eq. (8).
    """
def LogSe3(T: numpy.ndarray) -> numpy.ndarray:
    """
    Tangent vector [rho; phi] of a 4x4 pose.
    """
def LogSo3(R: numpy.ndarray) -> numpy.ndarray:
    """
    Rotation vector (rad, |phi| <= pi) of a rotation.
    """
def ReplayTracking(session: TrackingSession, mode: str = 'tight') -> TrackingEstimate:
    """
    Runs a whole session through 'tight' (the paper's EKF), 'loose' or 'ots-only' in one call; returns a TrackingEstimate.
    """
def ScoreByHiddenMarkers(session: TrackingSession, mode: str = 'tight', hide_every: int = 5, drop_every: int = 20) -> dict:
    """
    Scores an estimator without truth (real recordings; `mocomp evaluate --hidden-markers`): one marker of every hide_every-th frame and every drop_every-th frame whole (0: none) are hidden from it and predicted from its estimate (the defaults are the command's). Returns {hidden_rms_mm, hidden_max_mm, hidden_n, dropped_rms_mm, dropped_max_mm, dropped_n}; ValueError when nothing could be scored.
    """
def ScoreByOcclusionWindows(session: TrackingSession, mode: str = 'tight', kind: str = 'blackout', window_s: float = 0.2, period_s: float = 5.0) -> dict:
    """
    The occlusion test of a recording (`mocomp evaluate --blackout S / --single-marker S`): every marker ('blackout') or all but one ('single-marker') hidden for window_s, a window every period_s at every phase. Returns {n, rms_mm, max_mm, hold_rms_mm, hold_max_mm, windows: [{start_s, end_s, n, rms_mm, max_mm, hold_rms_mm, hold_max_mm}]}, hold_*: holding the last pose the OTS saw.
    """
def TargetEstimateFromEkf(ekf: OtsImuEkf) -> TargetEstimate:
    """
    The compensator's view of the EKF's newest state.
    """
