"""mocomp.sim: the simulated flexible-joint arm, the target's sensors (IMU, stereo OTS) and the
paper's experiments (task-space move, tracking session, motion compensation, calibration)."""
from mocomp._mocomp.sim import *  # noqa: F401,F403
