// shepherd workers: the master's live workers.
#include <iostream>

#include "absl/strings/str_format.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddWorkersCommand(CLI::App& app) {
  AddClientCommand(app, "workers", "List the master's live workers", JobArgument::kNone, "",
                   [](const ClientCall& call) {
    const proto::ListWorkersReply workers = ValueOrExit(call.client.Workers());
    if (call.options.json) {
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
