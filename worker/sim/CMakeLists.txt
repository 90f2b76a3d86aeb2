# shepherd_sim: the Box2D simulator of RM 3.3 e-pucks, arenas, missions and scores.
# No ZeroMQ, no protobuf: it links Box2D and common only.
shepherd_library(shepherd_sim
  SOURCES src/arena.cc src/world.cc src/physics.cc src/drive.cc src/neighbour_grid.cc
          src/sensors.cc src/box2d_timer.cc src/placement.cc src/missions.cc
          src/episode.cc src/numeric_platform.cc
  PUBLIC_LIBS shepherd_control_interface shepherd_common absl::status absl::statusor
  PRIVATE_LIBS box2d::box2d absl::str_format)
