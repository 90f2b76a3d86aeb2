# shepherd_dashboard: `shepherd dashboard`, a live web page of a master's jobs and workers: the
# board (what is shown), the feed (client API + status socket -> board), the downloads, the
# page and its HTTP server (cpp-httplib, server-sent events).
shepherd_library(shepherd_dashboard
  SOURCES src/board.cc src/snapshot_json.cc src/feed.cc src/downloads.cc src/page.cc
          src/server.cc
  PUBLIC_LIBS shepherd_proto shepherd_curve absl::status absl::statusor
  PRIVATE_LIBS shepherd_client shepherd_control shepherd_graphviz shepherd_json PkgConfig::HTTPLIB
               absl::strings absl::str_format)
