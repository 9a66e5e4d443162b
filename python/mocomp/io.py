"""mocomp.io: session folders (DESIGN.md section 5), calibration sessions, TUM trajectories and
the converters of other groups' recordings (EuRoC, Tabb). Malformed files raise ValueError
naming the file and the line."""
from mocomp._mocomp.io import *  # noqa: F401,F403
