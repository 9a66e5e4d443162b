"""
mocomp::calib (Ceres: calibration, smoother)
"""
from __future__ import annotations
import mocomp._mocomp.core
import numpy
import typing
__all__: list[str] = ['CalibrateTarget', 'CalibrationSession', 'ClosedFormRobotWorldHandEye', 'CrossCheckEkf', 'CrossValidateAxZb', 'CrossValidateRobotWorldHandEye', 'MarkerPredictionRms', 'SmoothSession', 'SmootherResult', 'SolveAxZb', 'SolveAxZbWithTimeOffset', 'SolveRobotWorldHandEye', 'SuggestPoses']
class CalibrationSession:
    """
    A calibration session: the arm's DH chain, the robot body's markers in M (N x 3, m), the samples (q: S x n link-side rad; markers: rows [sample, marker, x, y, z, quality] in W) and the tracker's noise.
    """
    chain: list[mocomp._mocomp.core.DhJoint]
    markers: numpy.ndarray
    q: numpy.ndarray
    robot_markers: numpy.ndarray
    def __init__(self) -> None:
        ...
    @property
    def num_samples(self) -> int:
        ...
    @property
    def ots(self) -> mocomp._mocomp.core.OtsSetup:
        """
        the tracker: per-marker noise and the quality threshold (core.OtsSetup)
        """
    @ots.setter
    def ots(self, arg0: mocomp._mocomp.core.OtsSetup) -> None:
        ...
class SmootherResult:
    """
    A smoothed session: estimate (a TrackingEstimate at the frame times, with P_pose) and summary (dict).
    """
    @property
    def estimate(self) -> mocomp._mocomp.core.TrackingEstimate:
        ...
    @property
    def summary(self) -> dict:
        ...
def CalibrateTarget(session: mocomp._mocomp.core.TrackingSession, estimate_geometry: bool = False, estimate_latency: bool = True, bootstrap: int = 20) -> dict:
    """
    The target platform from a hand-moved session: O_T_U (or the marker geometry, O from markers 0, 1, 2; bodies.target.markers), gravity W_g and the OTS latency, each with its 1-sigma, as the YAML of `mocomp calibrate --target-session`. The sigmas come from a parametric bootstrap of `bootstrap` replicates (sigma_method 'bootstrap'; three solves each), or with bootstrap=0 from the covariance, which is too small for this problem (covariance_sigma_* are kept beside them). ValueError for bootstrap 1 or below 0.
    """
def ClosedFormRobotWorldHandEye(session: CalibrationSession, method: str = 'shah') -> typing.Any:
    """
    OpenCV's calibrateRobotWorldHandEye ('shah' or 'li') on the fitted marker-body poses: (W_T_B, H_T_M), or None when it fails.
    """
def CrossCheckEkf(ekf: mocomp._mocomp.core.TrackingEstimate, smoother: SmootherResult, O_T_U: numpy.ndarray, probability: float = 0.99, max_disagreeing_fraction: float = 0.05) -> dict:
    """
    Compares the EKF's estimate with the smoother's, normalised by the covariance of their difference (P_ekf - P_smoother); flags the EKF where it disagrees beyond it.
    """
def CrossValidateAxZb(A: numpy.ndarray, B: numpy.ndarray, folds: int = 5, sigma_m: float = 0.001, sigma_rad: float = 0.001) -> dict:
    """
    k-fold cross-validation of SolveAxZb with contiguous folds: the pair RMS (rms_mm, rms_deg) of pairs predicted by X and Z fitted without them.
    """
def CrossValidateRobotWorldHandEye(session: CalibrationSession, folds: int = 5, estimate_kinematics: bool = False) -> dict:
    """
    k-fold cross-validation of SolveRobotWorldHandEye with contiguous folds of samples: the RMS (mm) of the measured markers predicted by a fit without their samples.
    """
def MarkerPredictionRms(session: CalibrationSession, W_T_B: numpy.ndarray, H_T_M: numpy.ndarray) -> float:
    """
    RMS marker prediction error (m) of a registration on the session's samples.
    """
def SmoothSession(session: mocomp._mocomp.core.TrackingSession, window_s: float = 0.0, marginalize: bool = True, solve_every_s: float = 0.0, compute_covariance: bool = True, max_iterations_per_step: int = 1) -> SmootherResult:
    """
    The windowed smoother over a session: a batch (window_s <= 0) or a fixed-lag window of window_s seconds, marginalising the states that leave (marginalize=False drops them), each step of the window solved with up to max_iterations_per_step iterations. Raises ValueError for invalid options.
    """
def SolveAxZb(A: numpy.ndarray, B: numpy.ndarray, sigma_m: float = 0.001, sigma_rad: float = 0.001) -> dict:
    """
    Pose-pair calibration A_i X = Z B_i (A, B: N x 4 x 4). Returns the keys of the YAML of `mocomp calibrate --a-poses` as a dict: X, Z, their sigmas, residuals (mm, deg), outlier_pairs, warnings, condition_number (of the correlations of X and Z), X_translation / Z_translation (the least determined direction and its sigma, mm), the rotation spreads.
    """
def SolveAxZbWithTimeOffset(t_A: numpy.ndarray, A: numpy.ndarray, t_B: numpy.ndarray, B: numpy.ndarray, bootstrap: int = 0) -> dict:
    """
    A_i X = Z B(t_i + offset) for two unsynchronised pose streams (times in s, poses N x 4 x 4): SolveAxZb's keys and the offset's, as the YAML of `mocomp calibrate`: time_offset_s with its sigmas (the cost's curvature, 10 time windows and, with bootstrap=N replicates, a block bootstrap over those windows).
    """
def SolveRobotWorldHandEye(session: CalibrationSession, opencv_start: bool = True, huber_sigmas: float = 3.0, outlier_sigmas: float = 5.0, estimate_kinematics: bool = False) -> dict:
    """
    W_T_B and H_T_M from the marker points (one Ceres problem, robust, weighted by the tracker's noise). Returns the keys of calibration.yaml as a dict: poses (4 x 4), sigmas {translation_mm, rotation_deg}, the 12 x 12 correlation, residuals (mm), samples and outlier_samples, warnings; with estimate_kinematics the corrections per joint (kinematic_corrections: da_mm, dalpha_deg, dd_mm, dtheta_deg and their sigma) and those held fixed; and the corrected chain. ValueError on bad input.
    """
def SuggestPoses(session: CalibrationSession, W_T_B: numpy.ndarray, H_T_M: numpy.ndarray, candidates: numpy.ndarray, count: int = 5) -> dict:
    """
    Which poses next (D-optimal): the `count` rows of `candidates` (K x n joint angles, rad) that shrink the registration's uncertainty most, greedily, for W_T_B and H_T_M fitted to `session`. Returns candidate (indices, in the order to take them), q, information_gain_nats, the sigmas now (sigma_W_T_B, sigma_H_T_M: m, rad) and after each suggestion (sigma_*_after, one row each).
    """
