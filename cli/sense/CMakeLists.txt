# shepherd_sense: `shepherd sense`'s scenes (proto/shepherd/scene.proto) built into a noise-free
# world, their sensor readings and their poses under fixed wheels, and the reports.
shepherd_library(shepherd_sense
  SOURCES src/scene.cc src/sense_format.cc
  PUBLIC_LIBS shepherd_sim shepherd_proto shepherd_common absl::status absl::statusor
  PRIVATE_LIBS shepherd_job absl::strings absl::str_format)
