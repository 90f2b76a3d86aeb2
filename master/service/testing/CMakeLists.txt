# Test code of the service, apart from the production libraries: linked by tests/, bench/ and
# fuzz/ only, never by shepherd-master.
# shepherd_service_testing: the synthetic engine (synthetic_engine.h) and its EngineFactory.
shepherd_library(shepherd_service_testing
  SOURCES synthetic_engine.cc
  PUBLIC_LIBS shepherd_service shepherd_engine absl::status absl::statusor
  PRIVATE_LIBS shepherd_common absl::strings absl::str_format)
# shepherd-master-testing: shepherd-master with the synthetic engine for every job, for the
# multi-process tests and bench/master_bench. Written next to shepherd-master (build/master/)
# so that both are found the same way.
add_executable(shepherd-master-testing master_testing_main.cc)
target_link_libraries(shepherd-master-testing PRIVATE shepherd_master_main shepherd_service_testing)
set_target_properties(shepherd-master-testing PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/master)
shepherd_defaults(shepherd-master-testing)
