# shepherd_eval: one evaluation request -> episode -> cost and score.
shepherd_library(shepherd_eval
  SOURCES src/evaluate.cc src/scenario_world.cc
  PUBLIC_LIBS shepherd_sim shepherd_control shepherd_job)
