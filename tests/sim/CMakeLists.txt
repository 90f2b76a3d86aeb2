shepherd_test(sim_test
  SOURCES sensors_test.cc missions_test.cc sheep_world_test.cc physics_test.cc
  LIBS shepherd_sim shepherd_sim_testing shepherd_control)
# Runs the `shepherd` binary (multi-process): needs the whole build.
shepherd_test(sim_process_test
  SOURCES process_determinism_test.cc
  LIBS shepherd_common
  LABELS e2e slow)
