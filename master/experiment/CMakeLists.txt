# shepherd_experiment: the paper's protocol as one job (experiment specs, design runs,
# assessment, the results folder), its report (box-plots, Friedman ranks, convergence) and
# the episode replay viewer. Rendering lives here, never in the simulator.
shepherd_library(shepherd_experiment
  SOURCES src/svg.cc src/trace.cc src/replay.cc src/spec.cc src/results.cc src/runner.cc
          src/master_client.cc src/report.cc
  PUBLIC_LIBS shepherd_sim shepherd_control shepherd_engine shepherd_eval shepherd_local
              shepherd_proto shepherd_common absl::status absl::statusor
  PRIVATE_LIBS absl::strings absl::str_format)
if(TARGET shepherd_service)
  target_link_libraries(shepherd_experiment PRIVATE shepherd_service)
  target_compile_definitions(shepherd_experiment PRIVATE SHEPHERD_HAVE_SERVICE)
endif()
