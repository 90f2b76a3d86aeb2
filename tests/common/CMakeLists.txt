shepherd_test(common_test
  SOURCES rng_test.cc seeds_test.cc statistics_test.cc genome_text_test.cc subprocess_test.cc
          exact_double_test.cc input_checks_test.cc
  LIBS shepherd_common shepherd_test_support)
shepherd_test(common_evaluations_csv_test SOURCES evaluations_csv_test.cc LIBS shepherd_common)
shepherd_test(common_job_test
  SOURCES simulation_settings_test.cc job_spec_test.cc scenario_spec_test.cc
  LIBS shepherd_job shepherd_test_support)
