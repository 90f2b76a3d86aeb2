// irace 3.x's target-runner calling convention, run as a child process (common/subprocess.h).
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "shepherd/common/subprocess.h"
#include "shepherd/local/local_runner.h"

namespace shepherd::local {
namespace {

// The number `token` is, if it is one entirely.
bool ReadNumber(const std::string& token, double* out) {
  char* end = nullptr;
  *out = std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size();
}

// One try: runs the target runner (found on PATH like irace's system2) in its folder, its
// stdout captured, and reads its last line.
absl::StatusOr<TargetRunnerOutput> CallOnce(const TargetRunner& runner, const TargetRunnerCall& call) {
  std::vector<std::string> args = absl::StrSplit(runner.command, ' ', absl::SkipEmpty());
  if (args.empty()) return absl::InvalidArgumentError("target runner: empty command");
  const std::string call_args = absl::StrCat(call.configuration_id, " ", call.instance_id, " ",
                                             call.seed, " ", call.instance, " ", call.switches);
  if (!runner.launcher.empty()) {
    // irace's process_launcher_args: the launcher's arguments with the runner and its call.
    std::string text = absl::StrReplaceAll(runner.launcher_args, {{"{targetRunner}", runner.command}});
    text = absl::StrReplaceAll(text, {{"{targetRunnerArgs}", call_args}});
    args = absl::StrSplit(text, ' ', absl::SkipEmpty());
    args.insert(args.begin(), runner.launcher);
  } else {
    args.push_back(call.configuration_id);
    args.push_back(call.instance_id);
    args.push_back(std::to_string(call.seed));
    args.push_back(call.instance);
    for (absl::string_view part : absl::StrSplit(call.switches, ' ', absl::SkipEmpty())) {
      args.emplace_back(part);
    }
  }
  SpawnOptions options;
  options.argv = args;
  options.search_path = true;
  options.working_dir = runner.working_dir;
  auto run = RunCapturingStdout(options);
  if (!run.ok()) {
    return absl::FailedPreconditionError(absl::StrCat("target runner ", run.status().message()));
  }
  // The exit status as a shell reports it (128 + signal for a killed process).
  const int status = run->exit.signal != 0 ? 128 + run->exit.signal : run->exit.code;
  const std::string& out = run->out;
  if (status != 0) {
    return absl::FailedPreconditionError(absl::StrCat(
        "target runner '", runner.command, "' exited with status ", status, " for configuration ",
        call.configuration_id, "; its output: ", out.substr(0, 300)));
  }
  // The last non-empty line; its first whitespace-separated token must be a number.
  std::vector<std::string> lines = absl::StrSplit(out, '\n', absl::SkipWhitespace());
  if (lines.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "target runner '", runner.command, "' printed nothing for configuration ", call.configuration_id));
  }
  std::istringstream last(lines.back());
  std::string cost, time;
  last >> cost >> time;
  TargetRunnerOutput result;
  if (!ReadNumber(cost, &result.cost)) {
    return absl::FailedPreconditionError(absl::StrCat(
        "target runner '", runner.command, "': the last line of its output is not a cost: '",
        lines.back(), "'"));
  }
  double seconds = 0;
  if (ReadNumber(time, &seconds) && seconds >= 0) result.time = seconds;
  return result;
}

}  // namespace

absl::StatusOr<TargetRunnerOutput> CallTargetRunner(const TargetRunner& runner,
                                                    const TargetRunnerCall& call) {
  // irace's exec.target.runner: `retries` tries that may fail, then the last one decides.
  for (int left = runner.retries; left > 0; --left) {
    auto output = CallOnce(runner, call);
    if (output.ok()) return output;
  }
  return CallOnce(runner, call);
}

TaskEvaluator TargetRunnerEvaluator(TargetRunner runner, std::string instance_id_suffix) {
  return [runner = std::move(runner), suffix = std::move(instance_id_suffix)](
             const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    TargetRunnerCall call;
    call.configuration_id = std::to_string(task.candidate);
    // irace's instance id: the instance's 1-based position in the instances list (not the
    // race's row, which irace keeps to itself).
    call.instance_id = std::to_string(task.instance_position + 1) + suffix;
    call.seed = task.seed;
    call.instance = task.instance;
    call.switches = task.controller;
    auto output = CallTargetRunner(runner, call);
    if (!output.ok()) return output.status();
    engine::EvaluationResult r;
    r.task_id = task.id;
    r.cost = output->cost;
    r.score = -output->cost;
    r.time = output->time;
    return r;
  };
}

TaskEvaluator TargetRunnerEvaluator(std::string command, std::string working_dir) {
  TargetRunner runner;
  runner.command = std::move(command);
  runner.working_dir = std::move(working_dir);
  return TargetRunnerEvaluator(std::move(runner));
}

}  // namespace shepherd::local
