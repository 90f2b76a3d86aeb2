# Multi-process tests: they start and stop their own shepherd-master, shepherd-worker and
# shepherd processes on loopback.
shepherd_test(e2e_service_test SOURCES service_e2e_test.cc
              LIBS shepherd_service shepherd_client shepherd_local shepherd_worker_lib cppzmq
              LABELS "e2e;slow" TIMEOUT 600)
add_dependencies(e2e_service_test shepherd-master shepherd-worker)
shepherd_test(e2e_cli_test SOURCES cli_e2e_test.cc LIBS shepherd_service LABELS "e2e;slow"
              TIMEOUT 300)
add_dependencies(e2e_cli_test shepherd-master-testing shepherd-worker shepherd)
shepherd_test(e2e_design_cli_test SOURCES design_cli_test.cc LIBS shepherd_control LABELS "e2e;slow"
              TIMEOUT 300)
add_dependencies(e2e_design_cli_test shepherd)
shepherd_test(e2e_curve_test SOURCES curve_e2e_test.cc LIBS shepherd_common LABELS "e2e;slow"
              TIMEOUT 120)
add_dependencies(e2e_curve_test shepherd-master shepherd-master-testing shepherd-worker shepherd)
shepherd_test(e2e_tune_cli_test SOURCES tune_cli_test.cc LIBS shepherd_common LABELS "e2e;slow"
              TIMEOUT 300)
add_dependencies(e2e_tune_cli_test shepherd synthetic_target)  # bench/, built with the tests
shepherd_test(e2e_tune_recovery_test SOURCES tune_recovery_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 300)
add_dependencies(e2e_tune_recovery_test shepherd synthetic_target)
shepherd_test(e2e_cli_input_test SOURCES cli_input_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 120)
add_dependencies(e2e_cli_input_test shepherd shepherd-master shepherd-worker)
shepherd_test(e2e_state_dir_test SOURCES state_dir_e2e_test.cc LIBS shepherd_service
              LABELS "e2e;slow" TIMEOUT 300)
add_dependencies(e2e_state_dir_test shepherd-master-testing shepherd-worker shepherd)
add_executable(connection_storm connection_storm.cc)
target_link_libraries(connection_storm PRIVATE shepherd_wire cppzmq)
shepherd_defaults(connection_storm)
shepherd_test(e2e_memory_test SOURCES memory_e2e_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 300)
add_dependencies(e2e_memory_test shepherd-master connection_storm)
# Its storms hold thousands of loopback ports: run alone, so no other test loses its port to them.
set_tests_properties(e2e_memory_test PROPERTIES RUN_SERIAL TRUE)
shepherd_test(e2e_worker_stop_test SOURCES worker_stop_e2e_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 180)
add_dependencies(e2e_worker_stop_test shepherd-master shepherd-worker shepherd)
shepherd_test(e2e_interrupt_test SOURCES interrupt_e2e_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 300)
add_dependencies(e2e_interrupt_test shepherd-master shepherd-worker shepherd)
shepherd_test(e2e_tune_irace_test SOURCES tune_irace_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 300)
shepherd_test_needs(e2e_tune_irace_test IRACE)
add_dependencies(e2e_tune_irace_test shepherd synthetic_target)
# The dashboard in headless Chromium (headless_browser.h) against shepherd-master and -worker.
shepherd_test(e2e_dashboard_test SOURCES dashboard_e2e_test.cc LIBS shepherd_common absl::strings
              LABELS "e2e;slow" TIMEOUT 300)
add_dependencies(e2e_dashboard_test shepherd shepherd-master shepherd-worker)
shepherd_test_needs(e2e_dashboard_test CHROMIUM)
# Scenario files: the nine simulate as their names; a file's job through `shepherd run`
# (master and workers) equals `shepherd design` in-process.
shepherd_test(e2e_scenario_test SOURCES scenario_e2e_test.cc LIBS shepherd_common
              LABELS "e2e;slow" TIMEOUT 600)
add_dependencies(e2e_scenario_test shepherd shepherd-master shepherd-worker)
# process.h includes testing/temp_dir.h (tests/CMakeLists.txt).
get_property(e2e_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(target ${e2e_targets})
  if(target MATCHES "^e2e_")
    target_link_libraries(${target} PRIVATE shepherd_test_support)
  endif()
endforeach()
