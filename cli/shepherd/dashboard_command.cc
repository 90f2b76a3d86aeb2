// shepherd dashboard: a live web page of a master's jobs and workers (cli/dashboard).
#include <cstdio>
#include <iostream>
#include <memory>

#include "absl/strings/numbers.h"
#include "absl/strings/match.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"
#include "shepherd/dashboard/server.h"

namespace shepherd::cli {
namespace {

// "HOST:PORT" (HOST may be [IPv6]); exits with one line when it is not.
void ParseListen(const std::string& text, std::string* host, int* port) {
  const std::size_t colon = text.rfind(':');
  int value = -1;
  if (colon == std::string::npos || colon == 0 ||
      !absl::SimpleAtoi(text.substr(colon + 1), &value) || value < 0 || value > 65535) {
    ExitWithError("--listen: '" + text + "' is not HOST:PORT (e.g. 127.0.0.1:8080; port 0: any)");
  }
  *host = text.substr(0, colon);
  if (host->size() > 2 && host->front() == '[' && host->back() == ']') {
    *host = host->substr(1, host->size() - 2);
  }
  *port = value;
}

bool Loopback(const std::string& host) {
  return absl::StartsWith(host, "127.") || host == "localhost" || host == "::1";
}

}  // namespace

void AddDashboardCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "dashboard",
      "Serve a live web page of the master's jobs (state, progress, evaluations/s, best cost and "
      "its convergence, the best design drawn, downloads) and workers (throughput)");
  auto options = std::make_shared<ServiceOptions>();
  auto listen = std::make_shared<std::string>("127.0.0.1:8080");
  cmd->add_option("--master", options->master, "the master's address")->capture_default_str();
  cmd->add_option("--timeout-ms", options->timeout_ms, "how long to wait for the master's reply")
      ->capture_default_str()
      ->check(command_line::PositiveInteger());
  cmd->add_option("--listen", *listen,
                  "HOST:PORT the page is served on (loopback unless told otherwise; the page "
                  "has no login: give another address only on a trusted network; port 0: any "
                  "free port)")
      ->capture_default_str();
  AddCurveOptions(cmd, &options->curve_master_key, &options->curve_key);
  cmd->callback([options, listen] {
    dashboard::DashboardOptions dashboard;
    ParseListen(*listen, &dashboard.host, &dashboard.port);
    dashboard.connection = {options->master, options->timeout_ms, CurveKeysOrExit(*options)};
    if (!Loopback(dashboard.host)) {
      std::fprintf(stderr,
                   "dashboard: serving on %s, which is not loopback: anyone who reaches it sees "
                   "every job and can download its results\n",
                   dashboard.host.c_str());
    }
    const absl::Status status = dashboard::Serve(dashboard, [&](int port) {
      const bool v6 = dashboard.host.find(':') != std::string::npos;
      std::cout << "dashboard: http://" << (v6 ? "[" + dashboard.host + "]" : dashboard.host)
                << ":" << port << "/ (master " << options->master << ")" << std::endl;
    });
    if (!status.ok()) ExitWithError(status);
  });
}

}  // namespace shepherd::cli
