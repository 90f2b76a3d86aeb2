// The shepherds' controller named on a command line (--shepherd): one resolution for every
// subcommand that runs episodes (replay, experiment; simulate can use it too).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <filesystem>

#include "absl/status/statusor.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/sim/robot_io.h"
#include "shepherd/common/scenario.h"

namespace shepherd::cli {

// `text` is a controller's text (an FSM string, an EvoCMY genome line, rwalk, still, manual)
// or the path of a file holding one (designs/*.fsm, *.genome; '#' lines are comments).
// Returns the text itself (file contents if it named a file).
inline absl::StatusOr<std::string> ControllerText(std::string_view text) {
  const std::string arg(text);
  std::error_code ec;
  if (arg.rfind("--", 0) != 0 && std::filesystem::is_regular_file(arg, ec)) {
    std::ifstream in(arg);
    std::ostringstream contents;
    contents << in.rdbuf();
    if (!in.good() && !in.eof()) {
      return absl::InvalidArgumentError("--shepherd: cannot read '" + arg + "'");
    }
    return contents.str();
  }
  return arg;
}

// The factory of `text` (see ControllerText) for `scenario` (which "manual" needs).
// Error: InvalidArgument naming what was wrong.
inline absl::StatusOr<sim::ControllerFactory> ResolveShepherdController(
    std::string_view text, const shepherd::Scenario& scenario) {
  auto controller = ControllerText(text);
  if (!controller.ok()) return controller.status();
  return control::MakeShepherdFactory(*controller, scenario);
}

}  // namespace shepherd::cli
