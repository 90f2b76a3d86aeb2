# shepherd_control: controllers (sheep C1-C3, Pistacchio FSMs and their strings, EvoCMY
# networks and genomes, R-Walk, manual designs) and the Pistacchio design space.
# Uses the simulator's reading types only (robot_io.h), never its physics.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/behaviours.cc)
  shepherd_library(shepherd_control
    SOURCES src/behaviours.cc src/sheep.cc src/simple_shepherds.cc
    PUBLIC_LIBS shepherd_sim shepherd_common absl::status absl::statusor)
endif()
