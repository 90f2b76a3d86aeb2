# shepherd_engine: Iterated F-race and evolution (the statistics they use are in common). Knows
# nothing of the network.
# Pistacchio's design space (configs/pistacchio/parameters.txt) is compiled in, so that an engine
# never depends on the working directory.
set(SHEPHERD_PISTACCHIO_SPACE ${PROJECT_SOURCE_DIR}/configs/pistacchio/parameters.txt)
set(SHEPHERD_PISTACCHIO_SPACE_CC ${CMAKE_CURRENT_BINARY_DIR}/pistacchio_space_text.cc)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SHEPHERD_PISTACCHIO_SPACE})
file(READ ${SHEPHERD_PISTACCHIO_SPACE} SHEPHERD_PISTACCHIO_TEXT)
configure_file(src/pistacchio_space_text.cc.in ${SHEPHERD_PISTACCHIO_SPACE_CC} @ONLY)

file(GLOB SHEPHERD_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
shepherd_library(shepherd_engine
  SOURCES ${SHEPHERD_ENGINE_SOURCES} ${SHEPHERD_PISTACCHIO_SPACE_CC}
  PUBLIC_LIBS shepherd_proto shepherd_common)
target_include_directories(shepherd_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
