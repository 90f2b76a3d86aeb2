#include "shepherd/dashboard/server.h"

#include <httplib.h>

#include <chrono>
#include <memory>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "shepherd/dashboard/board.h"
#include "shepherd/dashboard/downloads.h"
#include "shepherd/dashboard/page.h"
#include "shepherd/dashboard/snapshot_json.h"

namespace shepherd::dashboard {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

constexpr milliseconds kMinEventGap(250);
constexpr milliseconds kKeepAlive(15000);

void Send(const Download& d, httplib::Response& res) {
  res.status = d.http_status;
  if (!d.filename.empty()) {
    res.set_header("Content-Disposition", absl::StrCat("attachment; filename=\"", d.filename, "\""));
  }
  res.set_content(d.body, d.content_type);
}

// Routes /jobs/ID/NAME to `make`.
void AddJobRoute(httplib::Server& server, const std::string& name,
                 Download (*make)(const MasterConnection&, std::uint64_t),
                 const MasterConnection& connection) {
  server.Get(absl::StrCat(R"(/jobs/(\d+)/)", name), [make, connection](const httplib::Request& req,
                                                                       httplib::Response& res) {
    std::uint64_t id = 0;
    if (!absl::SimpleAtoi(req.matches[1].str(), &id)) {
      res.status = 400;
      res.set_content("bad job id\n", "text/plain");
      return;
    }
    Send(make(connection, id), res);
  });
}

// One event stream: the board whenever it changed (at most every kMinEventGap), a comment line
// when nothing changed for kKeepAlive. Stops when the browser goes away.
void StreamEvents(const Board* board, httplib::Response& res) {
  res.set_header("Cache-Control", "no-cache");
  struct State {
    std::uint64_t sent = ~0ULL;
    steady_clock::time_point last = steady_clock::time_point{};
  };
  auto state = std::make_shared<State>();
  res.set_chunked_content_provider(
      "text/event-stream", [board, state](std::size_t, httplib::DataSink& sink) {
        const auto wait = kMinEventGap - (steady_clock::now() - state->last);
        if (wait > milliseconds(0)) std::this_thread::sleep_for(wait);
        const std::uint64_t version = board->WaitForChange(state->sent, kKeepAlive);
        std::string message = ": keep-alive\n\n";
        if (version != state->sent) {
          const Snapshot snapshot = board->Get();
          message = absl::StrCat("data: ", SnapshotJson(snapshot), "\n\n");
          state->sent = snapshot.version;
        }
        state->last = steady_clock::now();
        return sink.write(message.data(), message.size());
      });
}

}  // namespace

absl::Status Serve(const DashboardOptions& options,
                   const std::function<void(int port)>& on_listening) {
  Board board(options.connection.master);
  httplib::Server server;
  // httplib's default also sets SO_REUSEPORT, which lets a second dashboard share the port
  // silently: only SO_REUSEADDR here, so an address in use is refused.
  server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof(yes));
  });
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(DashboardPage()), "text/html; charset=utf-8");
  });
  server.Get("/api/state", [&board](const httplib::Request&, httplib::Response& res) {
    res.set_content(SnapshotJson(board.Get()), "application/json");
  });
  server.Get("/events", [&board](const httplib::Request&, httplib::Response& res) {
    StreamEvents(&board, res);
  });
  AddJobRoute(server, R"(design\.txt)", &DesignText, options.connection);
  AddJobRoute(server, R"(design\.svg)", &DesignSvg, options.connection);
  AddJobRoute(server, R"(evaluations\.csv)", &EvaluationsCsv, options.connection);

  int port = options.port;
  if (port == 0) {
    port = server.bind_to_any_port(options.host);
    if (port <= 0) return absl::UnavailableError(absl::StrCat("cannot listen on ", options.host));
  } else if (!server.bind_to_port(options.host, port)) {
    return absl::UnavailableError(absl::StrCat("cannot listen on ", options.host, ":", port,
                                               " (in use, or not an address of this machine)"));
  }
  Feed feed(options.connection, &board);
  on_listening(port);
  if (!server.listen_after_bind()) return absl::InternalError("the HTTP server stopped");
  return absl::OkStatus();
}

}  // namespace shepherd::dashboard
