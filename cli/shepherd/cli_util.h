// Small helpers shared by the subcommands of `shepherd`.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

#include "CLI/CLI.hpp"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/command_line/command_line.h"

namespace shepherd::cli {

// Prints "shepherd: <message>" as one line on stderr and ends the running command with exit
// code `code` (non-zero). Use inside a subcommand's callback: it throws CLI::RuntimeError,
// which main()'s app.exit() turns into the exit code without printing anything more.
[[noreturn]] inline void ExitWithError(std::string_view message, int code = 1) {
  std::string line(message);
  for (char& c : line) {
    if (c == '\n') c = ' ';  // one line, whatever the message
  }
  std::fprintf(stderr, "shepherd: %s\n", line.c_str());
  std::fflush(stderr);
  throw CLI::RuntimeError(code == 0 ? 1 : code);
}

// The same for a failed status: its message is the line.
[[noreturn]] inline void ExitWithError(const absl::Status& status, int code = 1) {
  // Debian's abseil has its own string_view type.
  ExitWithError(std::string_view(status.message().data(), status.message().size()), code);
}

// Adds the JOB argument (a job id: a positive integer; "-1" or "x" is refused) to `command`.
inline CLI::Option* AddJobArgument(CLI::App* command, std::uint64_t* job, const std::string& help) {
  return command->add_option("JOB", *job, help)->check(command_line::PositiveInteger());
}

// The value of `result`; its error as one line and exit code 1 otherwise.
template <typename T>
T ValueOrExit(absl::StatusOr<T> result) {
  if (!result.ok()) ExitWithError(result.status());
  return *std::move(result);
}

}  // namespace shepherd::cli
