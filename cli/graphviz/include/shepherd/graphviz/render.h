// DOT text -> SVG, laid out by Graphviz's `dot` engine inside this process (libgvc), so no
// `dot` binary is run.
//
// Thread safety: Graphviz keeps global state; calls are serialised by a mutex inside, so any
// thread may call. Failure: InvalidArgument when the text is not a graph Graphviz can read,
// Internal when the layout or the SVG renderer fails (e.g. Graphviz's plugins are missing).
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace shepherd::graphviz {

absl::StatusOr<std::string> DotToSvg(std::string_view dot);

}  // namespace shepherd::graphviz
