# shepherd_command_line: what every binary's command line shares (CLI11): one-line errors with
# exit code 1, an unknown subcommand named, and integer checks that say what they want.
shepherd_library(shepherd_command_line
  SOURCES src/command_line.cc
  PUBLIC_LIBS CLI11::CLI11)
