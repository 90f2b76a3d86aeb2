// shepherd submit JOBFILE: sends a job to the master, prints its id.
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddSubmitCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("submit", "Submit a design job (a .txtpb job file) to the master");
  auto options = std::make_shared<ServiceOptions>();
  auto file = std::make_shared<std::string>();
  cmd->add_option("JOBFILE", *file, "job file, protobuf text format (configs/jobs/)")->required();
  AddServiceOptions(cmd, options.get());
  cmd->callback([options, file] {
    const proto::JobSpec spec = LoadJobOrExit(*file);
    client::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    const proto::SubmitJobReply reply = ValueOrExit(client.Submit(spec));
    if (options->json) {
      std::cout << ToJson(reply) << std::endl;
    } else {
      std::cout << reply.job_id() << std::endl;
    }
  });
}

}  // namespace shepherd::cli
