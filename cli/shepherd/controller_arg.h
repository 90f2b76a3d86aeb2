// The shepherds' controller named on a command line (--shepherd): one resolution for every
// subcommand that runs episodes (simulate, replay, experiment).
#pragma once

#include "scenario_arg.h"
#include "shepherd/eval/evaluate.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "absl/status/statusor.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/scenario.h"
#include "shepherd/common/utf8.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/control_interface/robot_io.h"

namespace shepherd::cli {

// `text` is a controller's text (an FSM string, an EvoCMY genome line, rwalk, still, manual)
// or the path of a file holding one (designs/*.fsm, *.genome; '#' lines are comments).
// Returns the text itself (file contents if it named a file). Errors, naming --shepherd: a
// single word with a '/' or a '.' that names no file ("no such file"), a folder, a file over
// kMaxInputFileBytes, or a file that is not text (its bytes are never echoed).
inline absl::StatusOr<std::string> ControllerText(std::string_view text) {
  const std::string arg(text);
  if (arg.rfind("--", 0) == 0) return arg;  // an FSM string
  std::error_code ec;
  if (!std::filesystem::exists(arg, ec)) {
    const bool one_word = arg.find_first_of(" \t\r\n") == std::string::npos;
    if (one_word && arg.find_first_of("/.") != std::string::npos) {
      return absl::NotFoundError("--shepherd: no such file '" + arg + "'");
    }
    return arg;
  }
  auto contents = ReadBoundedFile(arg, "--shepherd");
  if (!contents.ok()) return contents.status();
  bool plain = IsValidUtf8(*contents);
  for (const char c : *contents) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == 0x7F || (byte < 0x20 && c != '\n' && c != '\r' && c != '\t')) plain = false;
  }
  if (!plain) {
    return absl::InvalidArgumentError("--shepherd: '" + arg +
                                      "' is not a text file (it must hold an FSM string or an "
                                      "EvoCMY genome line)");
  }
  return *std::move(contents);
}

// The factory of `text` (see ControllerText) in `scenario` (eval::DesignedFactory: "manual" is
// the paper scenario's design).
// Error: InvalidArgument "--shepherd: ..." naming what was wrong.
inline absl::StatusOr<sim::ControllerFactory> ResolveShepherdController(
    std::string_view text, const ScenarioArg& scenario) {
  auto controller = ControllerText(text);
  if (!controller.ok()) return controller.status();
  auto factory = scenario.world ? eval::DesignedFactory(*controller, *scenario.world)
                                : control::MakeShepherdFactory(*controller, *scenario.paper);
  if (!factory.ok()) {
    return absl::InvalidArgumentError("--shepherd: " + std::string(factory.status().message()));
  }
  return factory;
}

}  // namespace shepherd::cli
