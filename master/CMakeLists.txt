# Master side: the design engines (no network), the service (job store, scheduler, worker
# registry, status publisher) and the master process. Nothing here that shepherd-master does
# not run: local runs, experiments, the report and the replay live on the client side (cli/).
add_subdirectory(engine)
add_subdirectory(service)
add_executable(shepherd-master main.cc)
target_link_libraries(shepherd-master PRIVATE shepherd_service CLI11::CLI11)
shepherd_defaults(shepherd-master)
