// `--dot FILE` and `--svg FILE` of `shepherd design` and `shepherd result`: a Pistacchio design
// drawn as a Graphviz digraph (control::FsmToDot: states with their behaviours, transitions
// with their conditions and probabilities), as DOT text or laid out and rendered to SVG in this
// process by Graphviz's library (shepherd/graphviz/render.h: no `dot` binary needed).
#pragma once

#include <fstream>
#include <iostream>
#include <string>

#include "cli_util.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/graphviz/render.h"

namespace shepherd::cli {

// The FSM of `controller` as DOT. Exits with one line naming `flag` if the controller is not an
// FSM string (an EvoCMY genome has no graph).
inline std::string FsmDotOrExit(const std::string& controller, const std::string& flag) {
  auto fsm = control::ParseFsm(controller);
  if (!fsm.ok()) {
    ExitWithError(flag + ": the design is not a Pistacchio finite-state machine (" +
                  std::string(fsm.status().message()) + ")");
  }
  return control::FsmToDot(*fsm, "design");
}

// Writes `text` to `path` ("-": stdout); exits with one line naming `flag` if it cannot.
inline void WriteDrawingOrExit(const std::string& text, const std::string& path,
                               const std::string& flag) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) ExitWithError(flag + ": cannot write " + path);
}

// --dot: the FSM of `controller` as a Graphviz file.
inline void WriteFsmDotOrExit(const std::string& controller, const std::string& path) {
  WriteDrawingOrExit(FsmDotOrExit(controller, "--dot"), path, "--dot");
}

// --svg: the FSM of `controller` drawn as SVG by Graphviz's library.
inline void WriteFsmSvgOrExit(const std::string& controller, const std::string& path) {
  WriteDrawingOrExit(ValueOrExit(graphviz::DotToSvg(FsmDotOrExit(controller, "--svg"))), path,
                     "--svg");
}

}  // namespace shepherd::cli
