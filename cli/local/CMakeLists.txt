# shepherd_local: runs an engine's tasks in this process (simulator threads or target-runner
# processes), for `shepherd design`, `shepherd tune`, `shepherd run` and in-process experiments.
shepherd_library(shepherd_local
  SOURCES src/local_runner.cc src/target_runner.cc src/simulator_evaluator.cc src/irace_scenario.cc src/irace_settings.cc src/race_record.cc src/irace_configurations.cc src/irace_forbidden.cc src/race_log.cc src/recovery.cc src/tune_setup.cc src/tune_run.cc src/tune_report.cc
  PUBLIC_LIBS shepherd_engine shepherd_irace shepherd_sim shepherd_eval shepherd_json absl::strings Threads::Threads)
