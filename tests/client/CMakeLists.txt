# The client library against a master on a thread of the test (tests/service/test_util.h).
shepherd_test(client_test SOURCES client_test.cc
              LIBS shepherd_client shepherd_service shepherd_service_testing shepherd_worker_lib cppzmq
                   shepherd_test_support
              TIMEOUT 120)
target_include_directories(client_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/service)
