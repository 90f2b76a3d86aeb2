# shepherd_local: runs an engine's tasks in this process (simulator threads or target-runner
# processes), for `shepherd design` and `shepherd tune`.
shepherd_library(shepherd_local
  SOURCES src/local_runner.cc src/target_runner.cc src/simulator_evaluator.cc src/irace_scenario.cc
  PUBLIC_LIBS shepherd_engine shepherd_sim absl::strings Threads::Threads)
if(TARGET shepherd_eval)
  target_link_libraries(shepherd_local PRIVATE shepherd_eval)
  target_compile_definitions(shepherd_local PRIVATE SHEPHERD_HAVE_EVAL)
endif()
