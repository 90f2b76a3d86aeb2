shepherd_test(control_behaviours_test
  SOURCES behaviours_test.cc sheep_test.cc
  LIBS shepherd_control)
shepherd_test(control_fsm_test
  SOURCES fsm_test.cc fsm_string_test.cc evocmy_test.cc design_space_test.cc
  LIBS shepherd_control)
shepherd_test(control_behaviours_world_test
  SOURCES behaviours_world_test.cc fsm_reads_test.cc
  LIBS shepherd_control shepherd_sim shepherd_sim_testing)
