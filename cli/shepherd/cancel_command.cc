// shepherd cancel JOB: stops a job (its evaluations so far stay in the store).
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddCancelCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("cancel", "Cancel a job");
  auto options = std::make_shared<ServiceOptions>();
  auto job = std::make_shared<std::uint64_t>(0);
  AddJobArgument(cmd, job.get(), "job id")->required();
  AddServiceOptions(cmd, options.get());
  cmd->callback([options, job] {
    client::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    const proto::JobStatus s = ValueOrExit(client.Cancel(*job));
    if (options->json) {
      std::cout << ToJson(s) << std::endl;
    } else {
      std::cout << "job " << s.job_id() << ": " << JobStateName(s.state()) << "\n";
    }
  });
}

}  // namespace shepherd::cli
