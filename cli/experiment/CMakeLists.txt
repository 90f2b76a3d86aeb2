# shepherd_experiment: the paper's protocol as one job (experiment specs, design runs in this
# process or as jobs on a master, assessment), writing the results folder the report reads.
shepherd_library(shepherd_experiment
  SOURCES src/spec.cc src/runner.cc src/master_client.cc
  PUBLIC_LIBS shepherd_report shepherd_sim shepherd_control shepherd_engine shepherd_eval
              shepherd_local shepherd_job shepherd_proto shepherd_common absl::status absl::statusor
  PRIVATE_LIBS shepherd_client absl::strings absl::str_format)
