"""mocomp: accurate robotic motion compensation in surgery.

Submodules: core (SE(3), kinematics, the EKF, the compensator), calib (calibration, the
smoother), sim (the simulator), io (files), eval (errors, consistency, cross-check), plot (the
paper's figures), report (`python -m mocomp.report RUN_DIR`) and broad (BROAD's HDF5 trials as
sessions, `python -m mocomp.broad`).
"""

__version__ = "0.1.0"
