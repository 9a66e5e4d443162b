# mocomp::sim_config: the YAML files of the simulated experiments (task-space configs,
# motion-compensation scenarios) and their result CSVs, beside the simulator they configure.
mocomp_add_library(sim_config
  SOURCES
    src/scenario_config.cc
    src/task_space_config.cc
    src/run_csv.cc
  PUBLIC_DEPS mocomp::sim mocomp::io)
