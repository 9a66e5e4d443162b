"""mocomp: accurate robotic motion compensation in surgery.

The C++ library's Python side: plots and reports of the `mocomp` command's outputs.
"""

__version__ = "0.1.0"
