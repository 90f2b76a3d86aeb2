# shepherd_experiment: the paper's protocol as one job (experiment specs, design runs,
# assessment, the results folder), its report (box-plots, Friedman ranks, convergence) and
# the episode replay viewer. Rendering lives here, never in the simulator.
set(SHEPHERD_EXPERIMENT_SOURCES
  src/svg.cc src/trace.cc src/replay.cc)
shepherd_library(shepherd_experiment
  SOURCES ${SHEPHERD_EXPERIMENT_SOURCES}
  PUBLIC_LIBS shepherd_sim shepherd_control shepherd_engine shepherd_common
              absl::status absl::statusor
  PRIVATE_LIBS absl::strings absl::str_format)
