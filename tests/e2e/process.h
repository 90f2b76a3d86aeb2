// Child processes for the multi-process tests: the shepherd-master (or shepherd-master-testing),
// shepherd-worker and shepherd binaries of this build (found through SHEPHERD_BINARY_DIR, set by shepherd_test).
#pragma once

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"

extern char** environ;

namespace shepherd::e2e {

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

// A child process; killed (SIGKILL) if still running when destroyed.
class Process {
 public:
  explicit Process(std::vector<std::string> args, const std::string& log_file = "/dev/null") {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(rc, 0) << "cannot start " << args[0];
    if (rc != 0) pid_ = -1;
  }
  ~Process() {
    if (Running()) Kill(SIGKILL);
    Wait();
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  void Kill(int signal) {
    if (pid_ > 0) kill(pid_, signal);
  }
  bool Running() {
    if (pid_ <= 0 || exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  // Waits for the exit (at most `timeout`); returns the exit code, or -signal, or 999 on timeout.
  int Wait(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (Running()) {
      if (std::chrono::steady_clock::now() > deadline) return 999;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (pid_ <= 0) return 998;
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) return -WTERMSIG(status_);
    return 997;
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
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

// Runs `shepherd ARGS` through the shell, capturing its output.
inline CommandResult RunCli(const std::string& args) {
  CommandResult r;
  const auto start = std::chrono::steady_clock::now();
  std::string command = CliBinary() + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.output.append(buffer, n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace shepherd::e2e
