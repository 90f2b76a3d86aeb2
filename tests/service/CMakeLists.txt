set(SHEPHERD_SERVICE_TEST_LIBS shepherd_service shepherd_service_testing shepherd_client
    shepherd_worker_lib cppzmq shepherd_test_support)
shepherd_test(service_job_store_test SOURCES job_store_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS})
shepherd_test(service_synthetic_engine_test SOURCES synthetic_engine_test.cc
              LIBS ${SHEPHERD_SERVICE_TEST_LIBS})
shepherd_test(service_master_test SOURCES master_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS}
              TIMEOUT 120)
shepherd_test(service_worker_results_test SOURCES worker_results_test.cc
              LIBS ${SHEPHERD_SERVICE_TEST_LIBS})
shepherd_test(service_ack_test SOURCES ack_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS})
# The master's parts on their own (private headers of master/service/src), no sockets or sleeps.
foreach(part scheduler worker_registry message_table checkpoint_rule numeric_platform_pin)
  shepherd_test(service_${part}_test SOURCES ${part}_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS})
  target_include_directories(service_${part}_test PRIVATE ${PROJECT_SOURCE_DIR}/master/service)
endforeach()
shepherd_test(service_limits_test SOURCES limits_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS}
              TIMEOUT 120)
# CURVE (curve_test_util.h shared): key files; the master with keys; the bytes on the wire.
foreach(part keys master wire)
  shepherd_test(service_curve_${part}_test SOURCES curve_${part}_test.cc
                LIBS ${SHEPHERD_SERVICE_TEST_LIBS} TIMEOUT 120)
  target_include_directories(service_curve_${part}_test PRIVATE ${PROJECT_SOURCE_DIR}/master/service)
endforeach()
shepherd_test(service_huge_budget_test SOURCES huge_budget_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS}
              TIMEOUT 120)
shepherd_test(service_job_stop_test SOURCES job_stop_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS})
shepherd_test(service_queued_test SOURCES queued_test.cc LIBS ${SHEPHERD_SERVICE_TEST_LIBS}
              TIMEOUT 120)
# The emulated cluster of bench/master_bench cluster against a real master (worker/process/testing).
shepherd_test(service_emulator_test SOURCES emulator_test.cc
              LIBS ${SHEPHERD_SERVICE_TEST_LIBS} shepherd_worker_testing TIMEOUT 120)
