// Child processes for the multi-process tests: the shepherd-master (or shepherd-master-testing),
// shepherd-worker and shepherd binaries of this build (found through SHEPHERD_BINARY_DIR, set by shepherd_test).
#pragma once

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/common/subprocess.h"
#include "testing/temp_dir.h"

namespace shepherd::e2e {

using ::shepherd::test_support::UniqueTempDir;  // testing/temp_dir.h

inline std::string BinaryDir() {
  const char* dir = std::getenv("SHEPHERD_BINARY_DIR");
  return dir ? dir : ".";
}
inline std::string MasterBinary() { return BinaryDir() + "/master/shepherd-master"; }
// shepherd-master with the synthetic engine for every job (test code, not in shepherd-master).
inline std::string SyntheticMasterBinary() { return BinaryDir() + "/master/shepherd-master-testing"; }
inline std::string WorkerBinary() { return BinaryDir() + "/worker/shepherd-worker"; }
inline std::string CliBinary() { return BinaryDir() + "/cli/shepherd"; }
inline std::string SourceDir() {
  const char* dir = std::getenv("SHEPHERD_SOURCE_DIR");
  return dir ? dir : ".";
}

// A child process (common/subprocess.h) with stdout and stderr appended to `log_file`;
// killed (SIGKILL) if still running when destroyed.
class Process {
 public:
  explicit Process(std::vector<std::string> args, const std::string& log_file = "/dev/null") {
    SpawnOptions options;
    options.argv = std::move(args);
    options.stdout_file = log_file;
    options.stderr_file = log_file;
    auto child = Subprocess::Spawn(options);
    EXPECT_TRUE(child.ok()) << child.status();
    if (child.ok()) child_.emplace(*std::move(child));
  }
  ~Process() {
    if (Running()) Kill(SIGKILL);
    if (child_) child_->Wait();
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return child_ ? child_->pid() : -1; }
  void Kill(int signal) {
    if (child_) child_->Signal(signal);
  }
  bool Running() { return child_ && child_->Running(); }
  // Waits for the exit (at most `timeout`); returns the exit code, or -signal, or 999 on timeout.
  int Wait(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (Running()) {
      if (std::chrono::steady_clock::now() > deadline) return 999;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!child_) return 998;
    const ExitStatus exit = child_->Wait();
    return exit.signal != 0 ? -exit.signal : exit.code;
  }

 private:
  std::optional<Subprocess> child_;
};

// A TCP port that was free a moment ago (for a master restarted on the same address).
inline int FreePort() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  close(fd);
  return ntohs(addr.sin_port);
}

struct MasterEndpoints {
  std::string listen, status;
};

// Starts `binary` (shepherd-master unless said otherwise) on `state_dir` and waits until it
// has bound its sockets.
inline std::unique_ptr<Process> StartMaster(const std::string& state_dir,
                                            const std::string& listen, const std::string& status,
                                            MasterEndpoints* endpoints,
                                            std::vector<std::string> extra = {},
                                            const std::string& binary = MasterBinary()) {
  std::filesystem::create_directories(state_dir);
  const auto file = std::filesystem::path(state_dir) / "master.endpoints";
  std::filesystem::remove(file);
  std::vector<std::string> args = {binary, "--listen", listen, "--status", status,
                                   "--state-dir", state_dir, "--heartbeat-ms", "200",
                                   "--checkpoint-ms", "100", "--log-level", "info"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto p = std::make_unique<Process>(args, state_dir + "/master.log");
  for (int i = 0; i < 1000; ++i) {
    std::ifstream in(file);
    if (in >> endpoints->listen >> endpoints->status) return p;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "the master did not start; see " << state_dir << "/master.log";
  return p;
}

inline std::unique_ptr<Process> StartWorker(const std::string& endpoint, int threads,
                                            const std::string& log_file,
                                            std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {WorkerBinary(), "--master", endpoint, "--threads",
                                   std::to_string(threads), "--log-level", "info"};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<Process>(args, log_file);
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  double seconds = 0;
};

// Runs `shepherd ARGS` through the shell, capturing its output (stdout and stderr).
// A whole file as a string ("" when it cannot be read).
inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `s` without trailing newlines and spaces.
inline std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

inline CommandResult RunCli(const std::string& args) {
  CommandResult r;
  const auto start = std::chrono::steady_clock::now();
  SpawnOptions options;
  options.argv = {"/bin/sh", "-c", CliBinary() + " " + args};
  options.stderr_to_stdout = true;
  auto run = RunCapturingStdout(options);
  if (!run.ok()) return r;
  r.output = std::move(run->out);
  r.exit_code = run->exit.signal == 0 ? run->exit.code : -1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace shepherd::e2e
