// `--dot FILE` of `shepherd design` and `shepherd result`: a Pistacchio design drawn as a
// Graphviz digraph (control::FsmToDot: states with their behaviours, transitions with their
// conditions and probabilities). Render with `dot -Tsvg FILE -o design.svg`.
#pragma once

#include <fstream>
#include <iostream>
#include <string>

#include "cli_util.h"
#include "shepherd/control/fsm_string.h"

namespace shepherd::cli {

// Writes the FSM of `controller` to `path` ("-": stdout). Exits with one line if the
// controller is not an FSM string (an EvoCMY genome has no graph) or the file cannot be written.
inline void WriteFsmDotOrExit(const std::string& controller, const std::string& path) {
  auto fsm = control::ParseFsm(controller);
  if (!fsm.ok()) {
    ExitWithError("--dot: the design is not a Pistacchio finite-state machine (" +
                  std::string(fsm.status().message()) + ")");
  }
  const std::string dot = control::FsmToDot(*fsm, "design");
  if (path == "-") {
    std::cout << dot;
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << dot;
  out.close();
  if (!out) ExitWithError("--dot: cannot write " + path);
}

}  // namespace shepherd::cli
