"""mocomp.core: SE(3)/SO(3), serial kinematics and the displacement observer options.

Poses are 4x4 numpy arrays; tangent vectors are [rho (m); phi (rad)].
"""
from mocomp._mocomp.core import *  # noqa: F401,F403
