// shepherd watch [JOB]: live progress from the master's status socket.
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddWatchCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "watch", "Follow a job (or every job) live: budget used, best cost, evaluations/s, workers");
  auto options = std::make_shared<ServiceOptions>();
  auto job = std::make_shared<std::uint64_t>(0);
  AddJobArgument(cmd, job.get(), "job id (default: every job, until interrupted)");
  AddServiceOptions(cmd, options.get());
  cmd->callback([options, job] {
    client::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    WatchJob(client, *job, options->json);
  });
}

}  // namespace shepherd::cli
