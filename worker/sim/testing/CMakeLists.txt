# Test code of the simulator, apart from shepherd_sim: linked by tests/ and bench/ only.
# shepherd_sim_testing: hand-placed scenes and the scaled arenas (scenes.h).
shepherd_library(shepherd_sim_testing
  SOURCES scenes.cc
  PUBLIC_LIBS shepherd_sim shepherd_common)
