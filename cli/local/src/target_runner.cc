// irace 3.x's target-runner calling convention, run as a child process (common/subprocess.h).
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "shepherd/common/subprocess.h"
#include "shepherd/local/local_runner.h"

namespace shepherd::local {
namespace {

// Runs the target runner (found on PATH like irace's system2) in `working_dir`, its stdout
// captured; exit_status as a shell reports it (128 + signal for a killed process).
struct ProcessOutput {
  int exit_status = 0;
  std::string out;
};

absl::StatusOr<ProcessOutput> RunProcess(const std::vector<std::string>& args,
                                         const std::string& working_dir) {
  SpawnOptions options;
  options.argv = args;
  options.search_path = true;
  options.working_dir = working_dir;
  auto run = RunCapturingStdout(options);
  if (!run.ok()) {
    return absl::FailedPreconditionError(absl::StrCat("target runner ", run.status().message()));
  }
  return ProcessOutput{run->exit.signal != 0 ? 128 + run->exit.signal : run->exit.code,
                       std::move(run->out)};
}

}  // namespace

TaskEvaluator TargetRunnerEvaluator(std::string command, std::string working_dir) {
  return [command = std::move(command), working_dir = std::move(working_dir)](
             const engine::EvaluationTask& task)
             -> absl::StatusOr<engine::EvaluationResult> {
    std::vector<std::string> args = absl::StrSplit(command, ' ', absl::SkipEmpty());
    if (args.empty()) return absl::InvalidArgumentError("target runner: empty command");
    args.push_back(std::to_string(task.candidate));
    // irace's instance id: the instance's 1-based position in the instances list (not the
    // race's row, which irace keeps to itself).
    args.push_back(std::to_string(task.instance_position + 1));
    args.push_back(std::to_string(task.seed));
    args.push_back(task.instance);
    for (absl::string_view part : absl::StrSplit(task.controller, ' ', absl::SkipEmpty())) {
      args.emplace_back(part);
    }
    auto output = RunProcess(args, working_dir);
    if (!output.ok()) return output.status();
    const std::string shown = output->out.substr(0, 300);
    if (output->exit_status != 0) {
      return absl::FailedPreconditionError(absl::StrCat(
          "target runner '", command, "' exited with status ", output->exit_status,
          " for configuration ", task.candidate, "; its output: ", shown));
    }
    // The last non-empty line; its first whitespace-separated token must be a number.
    std::vector<std::string> lines = absl::StrSplit(output->out, '\n', absl::SkipWhitespace());
    if (lines.empty()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "target runner '", command, "' printed nothing for configuration ", task.candidate));
    }
    std::istringstream last(lines.back());
    std::string token;
    last >> token;
    char* end = nullptr;
    const double cost = std::strtod(token.c_str(), &end);
    if (token.empty() || end != token.c_str() + token.size()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "target runner '", command, "': the last line of its output is not a cost: '",
          lines.back(), "'"));
    }
    engine::EvaluationResult r;
    r.task_id = task.id;
    r.cost = cost;
    r.score = -cost;
    return r;
  };
}

}  // namespace shepherd::local
