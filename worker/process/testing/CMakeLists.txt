# Test code of the worker, apart from shepherd_worker_lib: linked by tests/ and bench/ only,
# never by shepherd-worker.
# shepherd_worker_testing: the emulated cluster (emulator.h): many zero-cost worker nodes in one
# thread, each evaluation answered after an emulated time from a timer queue.
shepherd_library(shepherd_worker_testing
  SOURCES emulator.cc
  PUBLIC_LIBS absl::status
  PRIVATE_LIBS shepherd_worker_lib shepherd_wire shepherd_proto cppzmq spdlog::spdlog
               absl::strings)
# shepherd-worker-emulator: that emulator as a process, for bench/master_bench cluster. Written
# next to shepherd-worker (build/worker/).
add_executable(shepherd-worker-emulator emulator_main.cc)
target_link_libraries(shepherd-worker-emulator PRIVATE shepherd_worker_testing shepherd_worker_lib
                      shepherd_command_line shepherd_sim)
set_target_properties(shepherd-worker-emulator PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/worker)
shepherd_defaults(shepherd-worker-emulator)
