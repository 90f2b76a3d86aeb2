// shepherd jobs: lists the master's jobs.
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddJobsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("jobs", "List the master's jobs");
  auto options = std::make_shared<ServiceOptions>();
  AddServiceOptions(cmd, options.get());
  cmd->callback([options] {
    service::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    proto::Envelope req;
    req.mutable_list_jobs();
    proto::Envelope reply = CallOrExit(client, req);
    if (options->json) {
      std::cout << ToJson(reply.list_jobs_reply()) << std::endl;
      return;
    }
    std::cout << absl::StrFormat("%-5s %-10s %-20s %15s %12s\n", "ID", "STATE", "NAME",
                                 "EVALUATIONS", "BEST COST");
    for (const proto::JobStatus& j : reply.list_jobs_reply().jobs()) {
      std::cout << absl::StrFormat(
          "%-5d %-10s %-20s %15s %12s\n", j.job_id(), JobStateName(j.state()), j.name(),
          absl::StrFormat("%d/%d", j.results(), j.budget()),
          j.has_best() ? absl::StrFormat("%.6g", j.best().estimated_cost()) : "-");
    }
  });
}

}  // namespace shepherd::cli
