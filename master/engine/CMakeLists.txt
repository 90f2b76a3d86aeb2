# shepherd_engine: Iterated F-race, evolution, statistics. Knows nothing of the network.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/engine.cc)
  shepherd_library(shepherd_engine
    SOURCES src/engine.cc
    PUBLIC_LIBS shepherd_proto shepherd_common)
endif()
