# The `shepherd` command-line client. One file per subcommand (NAME_command.cc), each
# defining an AddNameCommand(CLI::App&) declared in commands.h.
file(GLOB SHEPHERD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(shepherd ${SHEPHERD_CLI_SOURCES})
target_link_libraries(shepherd PRIVATE shepherd_common CLI11::CLI11 spdlog::spdlog)
foreach(lib shepherd_sim shepherd_control shepherd_eval shepherd_engine shepherd_local shepherd_service
    shepherd_experiment)
  if(TARGET ${lib})
    target_link_libraries(shepherd PRIVATE ${lib})
  endif()
endforeach()
shepherd_defaults(shepherd)
