#include "shepherd/graphviz/render.h"

#include <graphviz/gvc.h>

#include <mutex>

#include "absl/strings/str_cat.h"

namespace shepherd::graphviz {
namespace {

std::mutex& GraphvizMutex() {
  static std::mutex mutex;
  return mutex;
}

// Graphviz's context, created once (it loads the plugins) and kept for the process.
GVC_t* Context() {
  static GVC_t* context = gvContext();
  return context;
}

}  // namespace

absl::StatusOr<std::string> DotToSvg(std::string_view dot) {
  std::lock_guard<std::mutex> lock(GraphvizMutex());
  GVC_t* gvc = Context();
  if (gvc == nullptr) return absl::InternalError("graphviz: no context (libgvc)");
  const std::string text(dot);  // agmemread needs a NUL-terminated string
  Agraph_t* graph = agmemread(text.c_str());
  if (graph == nullptr) return absl::InvalidArgumentError("graphviz: not a readable DOT graph");
  if (gvLayout(gvc, graph, "dot") != 0) {
    agclose(graph);
    return absl::InternalError("graphviz: the dot layout failed (is the dot plugin installed?)");
  }
  char* data = nullptr;
  unsigned int length = 0;
  const int rendered = gvRenderData(gvc, graph, "svg", &data, &length);
  std::string svg;
  if (rendered == 0 && data != nullptr) svg.assign(data, length);
  if (data != nullptr) gvFreeRenderData(data);
  gvFreeLayout(gvc, graph);
  agclose(graph);
  if (rendered != 0 || svg.empty()) {
    return absl::InternalError("graphviz: the SVG renderer failed (is the core plugin installed?)");
  }
  return svg;
}

}  // namespace shepherd::graphviz
