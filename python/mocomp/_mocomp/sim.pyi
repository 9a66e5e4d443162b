"""
mocomp::sim (Bullet arm, OTS, IMU, experiments)
"""
from __future__ import annotations
import mocomp._mocomp.core
import numpy
__all__: list[str] = ['CheckMotionCompensationScenario', 'HandHeldMotionOptions', 'ImuModelOptions', 'RunMotionCompensation', 'RunTaskSpaceMove', 'SimulateCalibration', 'SimulateTrackingSession', 'StereoOtsOptions', 'TrackingScenario']
class ImuModelOptions(mocomp._mocomp.core.ImuSetup):
    """
    The simulated IMU (DESIGN.md section 7): a core.ImuSetup (rate, white noise and bias random walks per sqrt(Hz)) and an initial bias drawn once. The EKF of a simulated session models the setup as it is.
    """
    def IsValid(self) -> tuple:
        """
        (ok, why)
        """
    def __copy__(self) -> ImuModelOptions:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> ImuModelOptions:
        """
        A copy.
        """
    def __init__(self) -> None:
        ...
    @property
    def initial_accel_bias_sigma(self) -> float:
        """
        m/s^2
        """
    @initial_accel_bias_sigma.setter
    def initial_accel_bias_sigma(self, arg0: float) -> None:
        ...
    @property
    def initial_gyro_bias_sigma(self) -> float:
        """
        rad/s
        """
    @initial_gyro_bias_sigma.setter
    def initial_gyro_bias_sigma(self, arg0: float) -> None:
        ...
class StereoOtsOptions(mocomp._mocomp.core.OtsStream):
    """
    The simulated stereo tracker: its frames' stream (core.OtsStream: rate, latency, quality threshold), two pinhole cameras W_T_C (2 x 4 x 4), their centroid noise (px, 1 sigma) and the markers' quality and reflections. The estimators' noise figures follow from this geometry.
    """
    centroid_noise_px: float
    focal_px: float
    reflection_offset_m: float
    def IsValid(self) -> tuple:
        """
        (ok, why)
        """
    def __copy__(self) -> StereoOtsOptions:
        """
        A copy.
        """
    def __deepcopy__(self, arg0: dict) -> StereoOtsOptions:
        """
        A copy.
        """
    def __init__(self) -> None:
        """
        The default rig: 1.4 m baseline.
        """
    @property
    def W_T_C(self) -> numpy.ndarray:
        """
        camera poses in W (z forward, x right), N x 4 x 4
        """
    @W_T_C.setter
    def W_T_C(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def low_quality_probability(self) -> float:
        """
        ... except for these, at 0.3
        """
    @low_quality_probability.setter
    def low_quality_probability(self, arg0: float) -> None:
        ...
    @property
    def quality_low(self) -> float:
        """
        marker quality uniform in [quality_low, 1] ...
        """
    @quality_low.setter
    def quality_low(self, arg0: float) -> None:
        ...
    @property
    def reflection_probability(self) -> float:
        """
        per marker and frame
        """
    @reflection_probability.setter
    def reflection_probability(self, arg0: float) -> None:
        ...
class HandHeldMotionOptions:
    """
    A target moved by hand: on every translation and rotation axis a sum of sines_per_axis sines with random phases and frequencies in [min_frequency_hz, max_frequency_hz]; their sum peaks at the axis' amplitude and starts at W_T_O0 (each sine starts at zero).
    """
    max_frequency_hz: float
    min_frequency_hz: float
    sines_per_axis: int
    def __init__(self) -> None:
        ...
    @property
    def W_T_O0(self) -> numpy.ndarray:
        """
        where the motion starts (4 x 4)
        """
    @W_T_O0.setter
    def W_T_O0(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def rotation_amplitude_rad(self) -> numpy.ndarray:
        """
        peak per axis of O (rad)
        """
    @rotation_amplitude_rad.setter
    def rotation_amplitude_rad(self, arg0: numpy.ndarray) -> None:
        ...
    @property
    def translation_amplitude_m(self) -> numpy.ndarray:
        """
        peak per axis of W (m)
        """
    @translation_amplitude_m.setter
    def translation_amplitude_m(self, arg0: numpy.ndarray) -> None:
        ...
class TrackingScenario:
    """
    A simulated target-tracking session (paper IV): hand-held or breathing motion of a 4-marker platform with an IMU, a stereo OTS with latency, occlusion phases [(start_s, end_s, [visible markers])].
    """
    W_g: numpy.ndarray
    breathing: bool
    duration_s: float
    seed: int
    @staticmethod
    def Default() -> TrackingScenario:
        ...
    def __init__(self) -> None:
        """
        The default 30 s hand-held session.
        """
    @property
    def filter_acceleration_model(self) -> str:
        """
        the EKF's use of the accelerometer (see OtsImuEkfOptions.acceleration_model)
        """
    @filter_acceleration_model.setter
    def filter_acceleration_model(self, arg1: str) -> None:
        ...
    @property
    def filter_jerk_density(self) -> float:
        """
        the EKF's white-jerk prior (m/s^3/sqrt(Hz))
        """
    @filter_jerk_density.setter
    def filter_jerk_density(self, arg1: float) -> None:
        ...
    @property
    def filter_snap_density(self) -> float:
        """
        the EKF's white-snap prior with the jerk as a state (m/s^4/sqrt(Hz))
        """
    @filter_snap_density.setter
    def filter_snap_density(self, arg1: float) -> None:
        ...
    @property
    def hand_held(self) -> HandHeldMotionOptions:
        """
        the target's motion unless breathing (HandHeldMotionOptions)
        """
    @hand_held.setter
    def hand_held(self, arg0: HandHeldMotionOptions) -> None:
        ...
    @property
    def imu(self) -> ImuModelOptions:
        """
        the target's IMU (ImuModelOptions)
        """
    @imu.setter
    def imu(self, arg0: ImuModelOptions) -> None:
        ...
    @property
    def ots(self) -> StereoOtsOptions:
        """
        the stereo OTS and its frames' rate and latency (StereoOtsOptions)
        """
    @ots.setter
    def ots(self, arg0: StereoOtsOptions) -> None:
        ...
    @property
    def phases(self) -> list:
        ...
    @phases.setter
    def phases(self, arg1: list[tuple[float, float, list[int]]]) -> None:
        ...
def CheckMotionCompensationScenario(path: str) -> str:
    """
    Reads a scenario file (config/scenarios/*.yaml) and returns its description; raises ValueError naming the file, the line and the problem.
    """
def RunMotionCompensation(scenario_file: str = '', mode: str = 'predictive', seed: int = -1, duration_s: float = 0.0, command_per_imu_sample: bool = False, accel_noise_density: float = 0.0, ots_latency_s: float = ..., acceleration_model: str = '', jerk_density: float = 0.0, snap_density: float = 0.0, motion_bank: str = '', process_noise_time_constant_s: float = ...) -> dict:
    """
    One motion-compensation run (paper V.B) of a scenario file (config/scenarios/*.yaml; empty: the default hand-held scenario) in 'paper' or 'predictive' mode; command_per_imu_sample: one command per IMU sample, as from `mocomp serve --compensate`, the robot extrapolating between them (default: one per robot cycle). accel_noise_density (m/s^2/sqrt(Hz)), ots_latency_s, acceleration_model, jerk_density and snap_density override the scenario's as `mocomp simulate`'s options of those names do, motion_bank as --motion-bank does (the priors' names apart by spaces) and process_noise_time_constant_s as --process-noise-time-constant does (0: no adaptation) (0, NaN or '': the scenario's; NaN only for process_noise_time_constant_s). Returns the summary (mm, deg; estimate_error_mm and command_error_mm: the EKF's estimate and the target the command implies, against the truth) and time series t_s, motion_m / motion_rad (target displacement and rotation), error_m / error_rad (tool error), correction (the observer's, 6), holding.
    """
def RunTaskSpaceMove(speed_mps: float = 0.1, use_observer: bool = True, seed: int = 1, perfect_model: bool = False) -> dict:
    """
    One 100 mm move of the task-space experiment (paper V.A) on the default scenario.
    Returns a dict with the summary (mm, deg, s) and the time series t_s (N), error_m (N x 3,
    true minus desired marker position in W) and error_rad (N x 3, rotation vector).
    """
def SimulateCalibration(num_samples: int = 40, seed: int = -1, bumped_samples: int = 2, moving_joints: list[int] = []) -> dict:
    """
    A simulated calibration session of the arm (a CalibrationSession) and its truth W_T_B, H_T_M, and the indices of the bumped samples.
    """
def SimulateTrackingSession(scenario: TrackingScenario) -> mocomp._mocomp.core.TrackingSession:
    """
    The session the scenario's sensors record, with the truth (IMU rate).
    """
