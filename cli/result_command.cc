// shepherd result JOB: the best design, its cost and a CSV of every evaluation.
#include <memory>

#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddResultCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "result", "Print a job's best design, its cost and the CSV of every evaluation");
  auto options = std::make_shared<ServiceOptions>();
  auto job = std::make_shared<std::uint64_t>(0);
  cmd->add_option("JOB", *job, "job id")->required();
  AddServiceOptions(cmd, options.get());
  cmd->callback([options, job] {
    service::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    proto::Envelope req;
    req.mutable_get_job_result()->set_job_id(*job);
    PrintResult(CallOrExit(client, req).job_result(), options->json);
  });
}

}  // namespace shepherd::cli
