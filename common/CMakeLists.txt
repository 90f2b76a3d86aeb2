# shepherd_common: seeds and random numbers, clocks, logging set-up, shared parameter spaces.
shepherd_library(shepherd_common
  SOURCES src/rng.cc src/seeds.cc src/log.cc
  PUBLIC_LIBS absl::status absl::statusor spdlog::spdlog)
