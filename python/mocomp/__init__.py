"""mocomp: accurate robotic motion compensation in surgery.

Submodules: core (SE(3), kinematics, the EKF, the compensator), calib (calibration, the
smoother), sim (the simulator), io (files), eval (errors, consistency, cross-check), plot (the
paper's figures), report (`python -m mocomp.report RUN_DIR`) and broad (BROAD's HDF5 trials as
sessions, `python -m mocomp.broad`).
"""



def __getattr__(name):
    # The version is CMake's project version, compiled into the extension (one place).
    if name == "__version__":
        from ._mocomp import __version__

        return __version__
    raise AttributeError(f"module 'mocomp' has no attribute {name!r}")
