# shepherd_common: seeds and random numbers, clocks, logging set-up, shared parameter spaces,
# statistics, the evaluations CSV.
shepherd_library(shepherd_common
  SOURCES src/rng.cc src/scenario.cc src/seeds.cc src/log.cc src/statistics.cc
          src/parameter_space.cc src/irace_format.cc src/irace_text.cc src/condition.cc
          src/condition_parser.cc src/evaluations_csv.cc
  PUBLIC_LIBS absl::status absl::statusor absl::strings spdlog::spdlog
  PRIVATE_LIBS absl::str_format)
add_subdirectory(curve)
