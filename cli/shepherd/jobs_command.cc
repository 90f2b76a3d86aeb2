// shepherd jobs: lists the master's jobs.
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddJobsCommand(CLI::App& app) {
  auto last = std::make_shared<int>(0);
  CLI::App* cmd = AddClientCommand(app, "jobs", "List the master's jobs", JobArgument::kNone, "",
                                   [last](const ClientCall& call) {
    const proto::ListJobsReply jobs =
        ValueOrExit(call.client.Jobs(static_cast<std::size_t>(*last)));
    if (call.options.json) {
      std::cout << ToJson(jobs) << std::endl;
      return;
    }
    std::cout << absl::StrFormat("%-5s %-10s %-20s %15s %12s  %s\n", "ID", "STATE", "NAME",
                                 "EVALUATIONS", "BEST COST", "OWNER");
    for (const proto::JobStatus& j : jobs.jobs()) {
      std::cout << absl::StrFormat(
          "%-5d %-10s %-20s %15s %12s  %s\n", j.job_id(), JobStateName(j.state()), j.name(),
          absl::StrFormat("%d/%d", j.results(), j.budget()),
          j.has_best() ? absl::StrFormat("%.6g", j.best().estimated_cost()) : "-",
          j.owner().empty() ? "-" : j.owner());
    }
  });
  cmd->add_option("--last", *last, "only the N most recent jobs (default: all)")
      ->check(command_line::NonNegativeInteger());
}

}  // namespace shepherd::cli
