"""mocomp.core: SE(3)/SO(3), serial kinematics, the displacement observer options, the OTS/IMU
EKF (step by step: OtsImuEkf; over a session: ReplayTracking), sessions in memory
(TrackingSession), the evaluation against truth and the motion compensator.

Poses are 4x4 numpy arrays, batches N x 4 x 4; tangent vectors are [rho (m); phi (rad)].
"""
from mocomp._mocomp.core import *  # noqa: F401,F403
