"""mocomp.calib: robot-world/hand-eye calibration (marker points, pose pairs), the windowed
smoother of a tracking session and its cross-check of the EKF.

Poses are 4x4 numpy arrays (batches N x 4 x 4); lengths in metres, angles in radians unless a
name says mm or deg. Bad input raises ValueError with the C++ message.
"""
from mocomp._mocomp.calib import *  # noqa: F401,F403
