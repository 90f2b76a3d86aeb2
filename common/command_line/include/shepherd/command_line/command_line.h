// The command line of every Shepherd binary (shepherd, shepherd-master, shepherd-worker): a bad
// flag, value or subcommand is one line on stderr ("PROGRAM: --threads: must be a positive
// integer, got '0' (see PROGRAM --help)") and exit code 1.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "CLI/CLI.hpp"

namespace shepherd::command_line {

// Parses argv into `app`, running the callbacks of the subcommands it selects. Returns nullopt
// when the program should go on; otherwise the code to exit with: 0 after --help or --version,
// the code of a CLI::RuntimeError thrown by a callback (which printed its own line), 1 after
// printing one line for any other parse error. With subcommands, an unknown first word is
// "unknown command 'WORD' (commands: ...)".
std::optional<int> Parse(CLI::App& app, int argc, const char* const* argv,
                         std::string_view program);

// Checks for integer options and arguments: digits only (no sign), within the range, else
// "must be a positive integer, got '-1'" (CLI11 adds the option's name in front).
CLI::Validator PositiveInteger();
CLI::Validator NonNegativeInteger();
CLI::Validator IntegerRange(std::uint64_t min, std::uint64_t max);

}  // namespace shepherd::command_line
