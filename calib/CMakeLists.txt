# mocomp::calib: core + Ceres + OpenCV (robot-world/hand-eye, smoother). See issue 4.
