shepherd_test(sim_test
  SOURCES sensors_test.cc missions_test.cc sheep_world_test.cc physics_test.cc
  LIBS shepherd_sim shepherd_control)
