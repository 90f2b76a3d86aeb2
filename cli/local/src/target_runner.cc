// irace 3.x's target-runner calling convention, run with posix_spawn.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "shepherd/local/local_runner.h"

extern char** environ;

namespace shepherd::local {
namespace {

struct ProcessOutput {
  int exit_status = 0;
  std::string out;
};

absl::StatusOr<ProcessOutput> RunProcess(const std::vector<std::string>& args,
                                         const std::string& working_dir) {
  int fds[2];
  if (pipe(fds) != 0) return absl::InternalError(absl::StrCat("pipe: ", std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    return absl::FailedPreconditionError(
        absl::StrCat("target runner '", args[0], "': cannot start: ", std::strerror(rc)));
  }
  ProcessOutput result;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      result.out.append(buffer, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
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
