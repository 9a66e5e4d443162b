"""
mocomp::io (session folders, TUM, converters)
"""
from __future__ import annotations
import mocomp._mocomp.calib
import mocomp._mocomp.core
import numpy
__all__: list[str] = ['ReadCalibrationSession', 'ReadDiodem', 'ReadEuroc', 'ReadRespiratoryTrace', 'ReadSession', 'ReadSessionConfig', 'ReadTabb', 'ReadTum', 'RecordingFilterOptions', 'ReplayTrackingToFiles', 'WriteCalibrationSession', 'WriteEstimate', 'WriteEstimateCsv', 'WriteSession', 'WriteTum']
def ReadCalibrationSession(dir: str) -> mocomp._mocomp.calib.CalibrationSession:
    """
    A calibration session folder (config.yaml, samples.csv, ots.csv).
    """
def ReadDiodem(omc_csv: str, imu_csv: str, segment: int = 1) -> mocomp._mocomp.core.TrackingSession:
    """
    One DIODEM segment (4 markers and its IMU) as a session; the tracker's straight-line fills left out; O_T_U, gravity and the offset still to calibrate (mocomp.calib.CalibrateTarget).
    """
def ReadEuroc(dir: str, marker_noise_m: float = 0.001) -> mocomp._mocomp.core.TrackingSession:
    """
    An EuRoC sequence as a session: the Vicon pose as three virtual markers, the IMU, the ground truth as truth (aligned in time and extrinsic to it; see the README).
    """
def ReadRespiratoryTrace(path: str) -> tuple:
    """
    A respiratory trace of the shared collection as (t_s (N), p_m (N x 3)): time from the frame counter (Frame / 60 s), positions in m; the samples `mocomp predict` sees.
    """
def ReadSession(dir: str, read_truth: bool = True) -> mocomp._mocomp.core.TrackingSession:
    """
    A session folder (config.yaml, imu.csv, ots.csv, truth/target.tum) as a TrackingSession.
    """
def ReadSessionConfig(path: str) -> mocomp._mocomp.core.OtsImuEkfOptions:
    """
    The filter setup (OtsImuEkfOptions) of a session's config.yaml.
    """
def ReadTabb(dir: str) -> dict:
    """
    The Tabb data set 1 (A_i X = Z B_i, metres) with its reference X and Z.
    """
def ReadTum(path: str) -> tuple:
    """
    A TUM trajectory as (t_s (N), poses (N x 4 x 4)).
    """
def RecordingFilterOptions() -> mocomp._mocomp.core.OtsImuEkfOptions:
    """
    The filter of a recording whose config does not choose one: the EKF's defaults with the process and marker noise matched to the innovations (process_noise_time_constant_s 0.05).
    """
def ReplayTrackingToFiles(session: mocomp._mocomp.core.TrackingSession, mode: str, tum_path: str, csv_path: str) -> dict:
    """
    What `mocomp estimate` does: ReplayTracking in 'tight', 'loose' or 'ots-only' mode, the estimate written as it is produced (the files of WriteEstimate with the filter files), without holding it; for sessions of hours. Returns rows, t_first_s, t_last_s, counters; rows is 0 (and nothing is written) when the filter never starts.
    """
def WriteCalibrationSession(dir: str, session: mocomp._mocomp.calib.CalibrationSession) -> None:
    """
    Writes a calibration session folder (config.yaml, samples.csv, ots.csv).
    """
def WriteEstimate(tum_path: str, csv_path: str, estimate: mocomp._mocomp.core.TrackingEstimate, with_filter_files: bool = True) -> None:
    """
    WriteTum of the trajectory and WriteEstimateCsv, the two files on two threads.
    """
def WriteEstimateCsv(path: str, estimate: mocomp._mocomp.core.TrackingEstimate, with_filter_files: bool = True) -> None:
    """
    The estimate as CSV (states, standard deviations) and, for a filter, FILE_nis.csv and FILE_counters.csv.
    """
def WriteSession(dir: str, session: mocomp._mocomp.core.TrackingSession) -> None:
    """
    Writes a session folder (DESIGN.md section 5).
    """
def WriteTum(path: str, t_s: list[float], poses: numpy.ndarray) -> None:
    """
    Writes a TUM trajectory.
    """
