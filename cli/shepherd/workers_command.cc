// shepherd workers: the master's live workers.
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddWorkersCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("workers", "List the master's live workers");
  auto options = std::make_shared<ServiceOptions>();
  AddServiceOptions(cmd, options.get());
  cmd->callback([options] {
    client::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    const proto::ListWorkersReply workers = ValueOrExit(client.Workers());
    if (options->json) {
      std::cout << ToJson(workers) << std::endl;
      return;
    }
    std::cout << absl::StrFormat("%-32s %-16s %7s %9s %10s %9s\n", "WORKER", "HOST", "THREADS",
                                 "RUNNING", "COMPLETED", "SEEN");
    for (const proto::WorkerInfo& w : workers.workers()) {
      std::cout << absl::StrFormat("%-32s %-16s %7d %9d %10d %7dms%s\n", w.worker_id(),
                                   w.hostname(), w.threads(), w.in_flight(), w.completed(),
                                   w.last_seen_ms_ago(), w.zero_cost() ? " (zero-cost)" : "");
    }
  });
}

}  // namespace shepherd::cli
