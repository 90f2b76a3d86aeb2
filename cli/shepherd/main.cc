// shepherd: the command-line client of the Shepherd design service.
#include <cstdlib>

#include "CLI/CLI.hpp"
#include "commands.h"
#include "shepherd/command_line/command_line.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Shepherd: automatic design of control software for robot shepherding\n"
      "(Garzon Ramos & Birattari, ICRA 2024). See README.md and docs/."};
  app.set_version_flag("--version", "shepherd 0.1.0");
  app.require_subcommand(1);
  shepherd::cli::AddSimulateCommand(app);
  shepherd::cli::AddSenseCommand(app);
  shepherd::cli::AddRunCommand(app);
  shepherd::cli::AddSubmitCommand(app);
  shepherd::cli::AddJobsCommand(app);
  shepherd::cli::AddStatusCommand(app);
  shepherd::cli::AddWatchCommand(app);
  shepherd::cli::AddResultCommand(app);
  shepherd::cli::AddCancelCommand(app);
  shepherd::cli::AddWorkersCommand(app);
  shepherd::cli::AddDashboardCommand(app);
  shepherd::cli::AddEvaluateCommand(app);
  shepherd::cli::AddTuneCommand(app);
  shepherd::cli::AddDesignCommand(app);
  shepherd::cli::AddReplayCommand(app);
  shepherd::cli::AddExperimentCommand(app);
  shepherd::cli::AddReportCommand(app);
  shepherd::cli::AddKeygenCommand(app);
  if (auto code = shepherd::command_line::Parse(app, argc, argv, "shepherd")) return *code;
  return EXIT_SUCCESS;
}
