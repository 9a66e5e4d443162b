# mocomp::offline: core only. What runs over a whole recorded session rather than in the loop:
# the replay through the estimators, the evaluation against truth or hidden markers, and the
# occlusion test. It allocates; the real-time code stays in core.
mocomp_add_library(offline
  SOURCES
    src/occlusion_test.cc
    src/tracking_evaluation.cc
    src/tracking_replay.cc
  PUBLIC_DEPS mocomp::core)
