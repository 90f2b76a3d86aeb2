// shepherd watch [JOB]: live progress from the master's status socket.

#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddWatchCommand(CLI::App& app) {
  AddClientCommand(
      app, "watch", "Follow a job (or every job) live: budget used, best cost, evaluations/s, workers",
      JobArgument::kOptional, "job id (default: every job, until interrupted)",
      [](const ClientCall& call) { WatchJob(call.client, call.job, call.options.json); });
}

}  // namespace shepherd::cli
