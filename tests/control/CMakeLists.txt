shepherd_test(control_behaviours_test
  SOURCES behaviours_test.cc sheep_test.cc
  LIBS shepherd_control)
