# shepherd_service: job store (SQLite), scheduler, worker registry, heartbeats, status
# publisher, and a synthetic engine for tests and benchmarks (testing/).
# shepherd_wire: the protocol's framing rules and the CURVE keys of clients, shared with the
# worker (which needs nothing else of the service).
shepherd_library(shepherd_wire
  SOURCES src/wire.cc src/curve.cc
  PUBLIC_LIBS shepherd_proto absl::status absl::statusor absl::strings cppzmq)
shepherd_library(shepherd_service
  SOURCES src/job_store.cc src/engine_factory.cc src/master.cc
          src/client.cc src/server_security.cc testing/synthetic_engine.cc
  PUBLIC_LIBS shepherd_wire shepherd_proto shepherd_common shepherd_engine cppzmq SQLite::SQLite3
              absl::status absl::statusor absl::strings absl::str_format spdlog::spdlog)
target_include_directories(shepherd_service PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
