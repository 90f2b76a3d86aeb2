// shepherd cancel JOB: stops a job (its evaluations so far stay in the store).
#include <iostream>

#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddCancelCommand(CLI::App& app) {
  AddClientCommand(app, "cancel", "Cancel a job", JobArgument::kRequired, "job id",
                   [](const ClientCall& call) {
                     const proto::JobStatus s = ValueOrExit(call.client.Cancel(call.job));
                     if (call.options.json) {
                       std::cout << ToJson(s) << std::endl;
                     } else {
                       std::cout << "job " << s.job_id() << ": " << JobStateName(s.state()) << "\n";
                     }
                   });
}

}  // namespace shepherd::cli
