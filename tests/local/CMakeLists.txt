shepherd_test(local_runner_test SOURCES local_runner_test.cc LIBS shepherd_local shepherd_test_support)
shepherd_test(local_irace_scenario_test SOURCES irace_scenario_test.cc
              LIBS shepherd_local shepherd_test_support)
