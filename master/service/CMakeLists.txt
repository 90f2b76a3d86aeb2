# shepherd_service: job store (SQLite) and the master in parts (src/: transport, access policy,
# worker registry, scheduler, job lifecycle, handlers, message router, status publisher; see
# docs/service.md "Inside the master"). Its test code (the synthetic engine) is
# shepherd_service_testing (testing/).
shepherd_library(shepherd_service
  SOURCES src/job_store.cc src/engine_factory.cc src/master.cc src/state_dir.cc
          src/transport.cc src/access_policy.cc src/worker_registry.cc src/scheduler.cc
          src/job_lifecycle.cc src/status_publisher.cc src/worker_handlers.cc
          src/request_handlers.cc src/message_router.cc
          src/server_security.cc src/wal_frames.cc src/wal_checkpointer.cc src/job_store_csv.cc
          src/numeric_platform_pin.cc
  PUBLIC_LIBS shepherd_wire shepherd_curve shepherd_job shepherd_proto shepherd_common
              shepherd_engine cppzmq SQLite::SQLite3 absl::status absl::statusor absl::strings
              absl::str_format absl::btree absl::flat_hash_set absl::node_hash_map
              spdlog::spdlog)
target_include_directories(shepherd_service PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
