// The subcommands of `shepherd`. Each is defined in its own NAME_command.cc and adds itself
// to the application; main.cc calls them in the order `shepherd --help` lists them.
// A command's callback reports errors as one line on stderr and a non-zero exit code
// (see ExitWithError in cli_util.h).
#pragma once

#include "CLI/CLI.hpp"

namespace shepherd::cli {

void AddSimulateCommand(CLI::App& app);
void AddSenseCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddSubmitCommand(CLI::App& app);
void AddJobsCommand(CLI::App& app);
void AddStatusCommand(CLI::App& app);
void AddWatchCommand(CLI::App& app);
void AddResultCommand(CLI::App& app);
void AddCancelCommand(CLI::App& app);
void AddWorkersCommand(CLI::App& app);
void AddDashboardCommand(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddTuneCommand(CLI::App& app);
void AddDesignCommand(CLI::App& app);
void AddReplayCommand(CLI::App& app);
void AddExperimentCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
void AddKeygenCommand(CLI::App& app);

}  // namespace shepherd::cli
