# shepherd_eval: one evaluation request -> episode -> cost and score.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/evaluate.cc)
  shepherd_library(shepherd_eval
    SOURCES src/evaluate.cc
    PUBLIC_LIBS shepherd_sim shepherd_control)
endif()
