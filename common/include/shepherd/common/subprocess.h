// Child processes, started one way everywhere (`shepherd run`'s master and workers, irace
// target runners, the multi-process tests, the master benchmark): posix_spawn with an argv,
// an optional environment, working folder and output files, then wait / signal.
// A Subprocess is owned by one thread; its destructor does not kill (see KillAndWait).
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace shepherd {

struct SpawnOptions {
  std::vector<std::string> argv;  // argv[0] is the program: a path, or a name on PATH if search_path
  bool search_path = false;
  std::optional<std::vector<std::string>> env;  // "NAME=value" entries; unset: this process's
  std::string working_dir;                      // empty: this process's
  // Where the child's stdout / stderr go: empty = this process's; a path = that file, created
  // if missing (mode 0644), appended to or truncated. stderr_to_stdout sends stderr wherever
  // stdout goes (then stderr_file is ignored).
  std::string stdout_file, stderr_file;
  bool append = true;
  bool stderr_to_stdout = false;
};

// How a child ended: exited with `code`, or killed by `signal` (then code is 0).
struct ExitStatus {
  int code = 0;
  int signal = 0;
  bool ok() const { return code == 0 && signal == 0; }
};

struct CapturedRun {
  ExitStatus exit;
  std::string out;  // everything it wrote to stdout
};

class Subprocess {
 public:
  // Starts the child. Error: FailedPrecondition "'ARGV0': cannot start: REASON".
  static absl::StatusOr<Subprocess> Spawn(const SpawnOptions& options);

  Subprocess(Subprocess&& other) noexcept;
  Subprocess& operator=(Subprocess&& other) noexcept;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  ~Subprocess() = default;

  pid_t pid() const { return pid_; }
  // Has it not exited yet? Reaps it if it has (never blocks).
  bool Running();
  // Blocks until it exits (retrying on EINTR) and returns how; again after that: the same.
  ExitStatus Wait();
  // Its exit status if it has exited, without blocking.
  std::optional<ExitStatus> TryWait();
  void Signal(int signal);

 private:
  friend absl::StatusOr<CapturedRun> RunCapturingStdout(const SpawnOptions& options);
  explicit Subprocess(pid_t pid) : pid_(pid) {}
  void Record(int wait_status);

  pid_t pid_ = -1;
  std::optional<ExitStatus> exit_;
};


// Runs `options` to its end with its stdout captured (options.stdout_file is ignored).
absl::StatusOr<CapturedRun> RunCapturingStdout(const SpawnOptions& options);

}  // namespace shepherd
