"""mocomp: accurate robotic motion compensation in surgery.

Submodules: core (SE(3), kinematics, the EKF, the compensator), calib (calibration, the
smoother), sim (the simulator), io (files), eval (errors, consistency, cross-check), plot (the
paper's figures) and report (`python -m mocomp.report RUN_DIR`).
"""

__version__ = "0.1.0"
