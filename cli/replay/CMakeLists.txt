# shepherd_replay: one episode recorded step by step (trace) and the animated replay page.
shepherd_library(shepherd_replay
  SOURCES src/trace.cc src/replay.cc src/replay_script.cc
  PUBLIC_LIBS shepherd_sim shepherd_control shepherd_common absl::status absl::statusor
  PRIVATE_LIBS shepherd_report absl::strings absl::str_format)
