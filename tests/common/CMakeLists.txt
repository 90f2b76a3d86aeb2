shepherd_test(common_test
  SOURCES rng_test.cc seeds_test.cc parameter_space_test.cc statistics_test.cc
  LIBS shepherd_common)
shepherd_test(common_evaluations_csv_test SOURCES evaluations_csv_test.cc LIBS shepherd_common)
