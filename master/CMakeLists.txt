# Master side: the design engines (no network), the service (job store, scheduler, worker
# registry, status publisher) and the master process. Nothing here that shepherd-master does
# not run: local runs, experiments, the report and the replay live on the client side (cli/);
# the synthetic engine and shepherd-master-testing live apart, in service/testing.
add_subdirectory(engine)
add_subdirectory(engine/testing)  # test code: shepherd_engine_testing
add_subdirectory(service)
add_subdirectory(service/testing)
# shepherd_master_main: the master process's command line and lifetime, as MasterMain(engines).
shepherd_library(shepherd_master_main
  SOURCES master_main.cc
  PUBLIC_LIBS shepherd_service
  PRIVATE_LIBS shepherd_common shepherd_command_line CLI11::CLI11)
add_executable(shepherd-master main.cc)
target_link_libraries(shepherd-master PRIVATE shepherd_master_main)
shepherd_defaults(shepherd-master)
