# Master side: the design engines (no network) and the service (job store, scheduler,
# worker registry, status publisher), and the master process.
add_subdirectory(engine)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()
