// shepherd status JOB: one job's state and progress.
#include <iostream>

#include "absl/strings/str_format.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddStatusCommand(CLI::App& app) {
  AddClientCommand(app, "status", "Show a job's state and progress", JobArgument::kRequired,
                   "job id", [](const ClientCall& call) {
    const proto::JobStatus s = ValueOrExit(call.client.Status(call.job));
    if (call.options.json) {
      std::cout << ToJson(s) << std::endl;
      return;
    }
    std::cout << "job:         " << s.job_id() << " " << s.name() << "\n"
              << "state:       " << JobStateName(s.state()) << "\n"
              << "method:      " << MethodName(s.spec().method()) << " on "
              << s.spec().scenario() << ", seed " << s.spec().seed() << "\n"
              << "evaluations: " << s.results() << " of " << s.budget() << " (" << s.in_flight()
              << " running)\n"
              << "iteration:   " << s.iteration() << "\n"
              << "rate:        " << absl::StrFormat("%.1f", s.evaluations_per_second())
              << " evaluations/s, " << s.workers() << " workers\n";
    if (s.has_best()) {
      std::cout << "best cost:   " << absl::StrFormat("%.6g", s.best().estimated_cost()) << "\n"
                << "best design: " << s.best().controller() << "\n";
    }
    if (!s.error().empty()) std::cout << "error:       " << s.error() << "\n";
  });
}

}  // namespace shepherd::cli
