# shepherd_engine: Iterated F-race and evolution (the statistics they use are in common). Knows
# nothing of the network. Pistacchio's design space comes compiled in from shepherd_common
# (pistacchio_space.h).
file(GLOB SHEPHERD_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
shepherd_library(shepherd_engine
  SOURCES ${SHEPHERD_ENGINE_SOURCES}
  PUBLIC_LIBS shepherd_proto shepherd_common shepherd_irace shepherd_job)
target_include_directories(shepherd_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
