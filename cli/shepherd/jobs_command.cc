// shepherd jobs: lists the master's jobs.
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddJobsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("jobs", "List the master's jobs");
  auto options = std::make_shared<ServiceOptions>();
  auto last = std::make_shared<int>(0);
  cmd->add_option("--last", *last, "only the N most recent jobs (default: all)")
      ->check(command_line::NonNegativeInteger());
  AddServiceOptions(cmd, options.get());
  cmd->callback([options, last] {
    client::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    const proto::ListJobsReply jobs = ValueOrExit(client.Jobs(static_cast<std::size_t>(*last)));
    if (options->json) {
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
}

}  // namespace shepherd::cli
