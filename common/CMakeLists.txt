# shepherd_common: seeds and random numbers, clocks, logging set-up, statistics, the evaluations
# CSV, simulation settings and their validator, the genome text, the bounded reader of input
# files, UTF-8 and endpoint checks, the process spawner. No protobuf (the simulator links it).
# irace's language is irace/ (shepherd_irace).
# Pistacchio's design space (configs/pistacchio/parameters.txt) is compiled in, once, for the
# engine and the controllers (pistacchio_space.h).
set(SHEPHERD_PISTACCHIO_SPACE ${PROJECT_SOURCE_DIR}/configs/pistacchio/parameters.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SHEPHERD_PISTACCHIO_SPACE})
file(READ ${SHEPHERD_PISTACCHIO_SPACE} SHEPHERD_PISTACCHIO_TEXT)
configure_file(src/pistacchio_space.cc.in ${CMAKE_CURRENT_BINARY_DIR}/pistacchio_space.cc @ONLY)

shepherd_library(shepherd_common
  SOURCES src/rng.cc src/scenario.cc src/seeds.cc src/log.cc src/statistics.cc
          src/evaluations_csv.cc
          src/simulation_settings.cc src/genome_text.cc src/exact_double.cc src/subprocess.cc
          src/bounded_file.cc src/utf8.cc src/endpoint.cc src/start_disc.cc
          ${CMAKE_CURRENT_BINARY_DIR}/pistacchio_space.cc
  PUBLIC_LIBS absl::status absl::statusor absl::strings spdlog::spdlog
  PRIVATE_LIBS absl::str_format Boost::boost)

add_subdirectory(irace)
add_subdirectory(job)
add_subdirectory(curve)
add_subdirectory(command_line)
