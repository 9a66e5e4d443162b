"""mocomp.sim: the simulated flexible-joint arm and the paper's experiments."""
from mocomp._mocomp.sim import *  # noqa: F401,F403
