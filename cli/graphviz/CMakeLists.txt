# shepherd_graphviz: a Graphviz graph (DOT text) laid out and drawn as SVG in-process with
# Graphviz's own library (libgvc), for the dashboard and `--svg` of `design` / `result`.
shepherd_library(shepherd_graphviz
  SOURCES src/render.cc
  PUBLIC_LIBS absl::status absl::statusor
  PRIVATE_LIBS PkgConfig::GVC absl::strings)
