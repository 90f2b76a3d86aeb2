#include "shepherd/common/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"

extern char** environ;

namespace shepherd {
namespace {

std::vector<char*> Pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  out.reserve(strings.size() + 1);
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// posix_spawn with `options`; `stdout_fd` >= 0 replaces the stdout file (for a pipe), and
// `close_fd` >= 0 is closed in the child.
absl::StatusOr<pid_t> SpawnWith(const SpawnOptions& options, int stdout_fd, int close_fd) {
  if (options.argv.empty()) return absl::InvalidArgumentError("spawn: empty argv");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const int flags = O_WRONLY | O_CREAT | (options.append ? O_APPEND : O_TRUNC);
  if (stdout_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stdout_fd, STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, stdout_fd);
  } else if (!options.stdout_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, options.stdout_file.c_str(), flags,
                                     0644);
  }
  if (close_fd >= 0) posix_spawn_file_actions_addclose(&actions, close_fd);
  if (options.stderr_to_stdout) {
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  } else if (!options.stderr_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, options.stderr_file.c_str(), flags,
                                     0644);
  }
  if (!options.working_dir.empty()) {
    posix_spawn_file_actions_addchdir_np(&actions, options.working_dir.c_str());
  }
  std::vector<std::string> args = options.argv;
  std::vector<char*> argv = Pointers(args);
  std::vector<std::string> env = options.env.value_or(std::vector<std::string>{});
  std::vector<char*> envp = Pointers(env);
  char** child_env = options.env ? envp.data() : environ;
  pid_t pid = -1;
  const int rc = options.search_path
                     ? posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), child_env)
                     : posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), child_env);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("'", options.argv[0], "': cannot start: ", std::strerror(rc)));
  }
  return pid;
}

}  // namespace

absl::StatusOr<Subprocess> Subprocess::Spawn(const SpawnOptions& options) {
  auto pid = SpawnWith(options, -1, -1);
  if (!pid.ok()) return pid.status();
  return Subprocess(*pid);
}

Subprocess::Subprocess(Subprocess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)), exit_(std::exchange(other.exit_, std::nullopt)) {}

Subprocess& Subprocess::operator=(Subprocess&& other) noexcept {
  pid_ = std::exchange(other.pid_, -1);
  exit_ = std::exchange(other.exit_, std::nullopt);
  return *this;
}

void Subprocess::Record(int wait_status) {
  ExitStatus e;
  if (WIFEXITED(wait_status)) e.code = WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) e.signal = WTERMSIG(wait_status);
  exit_ = e;
}

std::optional<ExitStatus> Subprocess::TryWait() {
  if (exit_ || pid_ <= 0) return exit_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) Record(status);
  return exit_;
}

bool Subprocess::Running() { return pid_ > 0 && !TryWait().has_value(); }

ExitStatus Subprocess::Wait() {
  if (exit_ || pid_ <= 0) return exit_.value_or(ExitStatus{});
  int status = 0;
  pid_t r;
  while ((r = waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  if (r == pid_) {
    Record(status);
  } else {
    exit_ = ExitStatus{};  // not our child any more (reaped elsewhere)
  }
  return *exit_;
}

void Subprocess::Signal(int signal) {
  if (pid_ > 0 && !exit_) kill(pid_, signal);
}

absl::StatusOr<CapturedRun> RunCapturingStdout(const SpawnOptions& options) {
  int fds[2];
  if (pipe(fds) != 0) return absl::InternalError(absl::StrCat("pipe: ", std::strerror(errno)));
  auto pid = SpawnWith(options, fds[1], fds[0]);
  close(fds[1]);
  if (!pid.ok()) {
    close(fds[0]);
    return pid.status();
  }
  CapturedRun run;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      run.out.append(buffer, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  Subprocess child(*pid);
  run.exit = child.Wait();
  return run;
}

}  // namespace shepherd
