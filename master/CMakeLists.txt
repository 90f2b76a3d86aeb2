# Master side: the design engines (no network) and the service (job store, scheduler,
# worker registry, status publisher), and the master process.
add_subdirectory(engine)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiment/CMakeLists.txt)
  add_subdirectory(experiment)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
  add_executable(shepherd-master main.cc)
  target_link_libraries(shepherd-master PRIVATE shepherd_service CLI11::CLI11)
  shepherd_defaults(shepherd-master)
endif()
