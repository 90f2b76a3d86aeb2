// `shepherd dashboard`: the web page and its HTTP server (cpp-httplib). Routes:
//   GET /                          the page (static; everything on it comes from /events)
//   GET /events                    server-sent events: the board as JSON (snapshot_json.h)
//                                  at each change, at most 4 a second, a comment every 15 s
//   GET /api/state                 the board as JSON, once
//   GET /jobs/ID/design.txt        the best design's text (attachment)
//   GET /jobs/ID/design.svg        the best design drawn as a state machine
//   GET /jobs/ID/evaluations.csv   every finished evaluation (attachment)
//
// Serve blocks until the process ends; it owns the board, the feed and the server.
#pragma once

#include <functional>
#include <string>

#include "absl/status/status.h"
#include "shepherd/dashboard/feed.h"

namespace shepherd::dashboard {

struct DashboardOptions {
  MasterConnection connection;
  std::string host = "127.0.0.1";  // loopback unless told otherwise
  int port = 8080;                 // 0: any free port
};

// Binds host:port, calls `on_listening` with the port bound, then serves. Failure:
// Unavailable when the address cannot be bound; Internal when the server stops.
absl::Status Serve(const DashboardOptions& options,
                   const std::function<void(int port)>& on_listening);

}  // namespace shepherd::dashboard
