"""
mocomp C++ library: core (SE(3), kinematics, the EKF, the compensator), calib (calibration, the smoother), sim (the simulator), io (files).
"""
from __future__ import annotations
from . import core
from . import calib
from . import sim
from . import io
__all__: list[str] = ['calib', 'core', 'io', 'sim']
__version__: str = '0.1.0'
