# The client side: the `shepherd` command-line client (shepherd/: one NAME_command.cc per
# subcommand, each defining an AddNameCommand(CLI::App&) declared in shepherd/commands.h) and the
# libraries only clients use: the client of a master (client/), local runs (local/), experiments
# (experiment/), the report (report/), the replay viewer (replay/), `shepherd sense`'s scenes
# (sense/), the live dashboard (dashboard/) and Graphviz drawings (graphviz/). None of them runs
# in shepherd-master (docs/architecture.md).
add_subdirectory(client)
add_subdirectory(local)
add_subdirectory(report)
add_subdirectory(replay)
add_subdirectory(experiment)
add_subdirectory(sense)
add_subdirectory(graphviz)
add_subdirectory(dashboard)

# The program is built here, not in shepherd/, so that it stays build/cli/shepherd.
file(GLOB SHEPHERD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shepherd/*.cc)
add_executable(shepherd ${SHEPHERD_CLI_SOURCES})
# The client side links no master library (no SQLite, no server code): it talks to a master
# through shepherd_client and runs engines in-process through shepherd_engine.
target_link_libraries(shepherd PRIVATE shepherd_common shepherd_sim shepherd_control shepherd_eval
                      shepherd_engine shepherd_job shepherd_local shepherd_client shepherd_curve
                      shepherd_experiment shepherd_report shepherd_replay shepherd_sense shepherd_dashboard shepherd_graphviz shepherd_command_line shepherd_json CLI11::CLI11
                      spdlog::spdlog)
shepherd_defaults(shepherd)
