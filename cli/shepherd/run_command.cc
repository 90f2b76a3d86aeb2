// shepherd run JOBFILE: the embedded default. Starts a master and local workers on this
// machine (the shepherd-master and shepherd-worker binaries installed next to `shepherd`),
// runs the job to the end with the live progress bar, prints the best design and its cost,
// and stops them.
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <csignal>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "cli_util.h"
#include "commands.h"
#include "service_cli.h"
#include "shepherd/common/subprocess.h"

namespace shepherd::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  ServiceOptions service;
  std::string job_file;
  int workers = 1;
  int threads = 0;
  std::string state_dir;
  std::string log_level = "warn";
  bool zero_cost = false;
  std::string master_binary;  // empty: shepherd-master, found as FindBinary says
};

// `name` next to this executable, in the build tree's sibling folder, or on PATH.
std::string FindBinary(const std::string& name, const std::string& build_folder) {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& candidate :
         {self.parent_path() / name, self.parent_path().parent_path() / build_folder / name}) {
      if (fs::exists(candidate)) return candidate.string();
    }
  }
  if (const char* path = std::getenv("PATH")) {
    std::string_view rest(path);
    while (!rest.empty()) {
      std::size_t colon = rest.find(':');
      fs::path candidate = fs::path(std::string(rest.substr(0, colon))) / name;
      if (fs::exists(candidate)) return candidate.string();
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  ExitWithError(absl::StrCat("cannot find ", name, " next to shepherd or on PATH"));
}

Subprocess Spawn(const std::vector<std::string>& args) {
  SpawnOptions options;
  options.argv = args;
  auto child = Subprocess::Spawn(options);
  if (!child.ok()) ExitWithError(child.status());
  return *std::move(child);
}

// SIGINT or SIGTERM to `shepherd run` stops its master and workers before it exits 130: without
// this the default action ended `run` alone and left them running. The handler only makes
// async-signal-safe calls (kill, waitpid, nanosleep, write, _exit) on a fixed table of pids.
constexpr int kMaxTrackedChildren = 1024;
volatile sig_atomic_t g_children = 0;
pid_t g_child_pids[kMaxTrackedChildren];

void Track(const Subprocess& child) {
  if (g_children < kMaxTrackedChildren) {
    g_child_pids[g_children] = child.pid();
    g_children = g_children + 1;
  }
}

extern "C" void StopChildrenAndExit(int) {
  const int n = g_children;
  for (int i = 0; i < n; ++i) kill(g_child_pids[i], SIGTERM);
  // They stop within a second (their simulations check a stop flag); SIGKILL after 10 s.
  const timespec tick = {0, 20'000'000};
  for (int waited = 0, left = n; left > 0; waited += 20) {
    left = 0;
    for (int i = 0; i < n; ++i) {
      if (g_child_pids[i] <= 0) continue;
      if (waitpid(g_child_pids[i], nullptr, WNOHANG) != 0) {
        g_child_pids[i] = -1;  // reaped, or not ours any more
      } else if (waited >= 10'000) {
        kill(g_child_pids[i], SIGKILL);
      } else {
        ++left;
      }
    }
    if (left > 0) nanosleep(&tick, nullptr);
  }
  static const char kMessage[] = "shepherd: interrupted; the master and workers were stopped\n";
  (void)!write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
  _exit(130);
}

// SIGTERM, then SIGKILL after a grace period.
void StopAll(std::vector<Subprocess>& children) {
  for (Subprocess& c : children) c.Signal(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (Subprocess& c : children) {
    while (c.Running()) {
      if (std::chrono::steady_clock::now() > deadline) {
        c.Signal(SIGKILL);
        c.Wait();
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  children.clear();
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a job to the end on this machine (starts a master and local workers; Ctrl-C stops "
             "them and exits 130)");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("JOBFILE", o->job_file, "job file, protobuf text format (configs/jobs/)")
      ->required();
  cmd->add_option("--workers", o->workers, "worker processes")->capture_default_str()
      ->check(command_line::PositiveInteger());
  cmd->add_option("--threads", o->threads, "simulation threads per worker (default: cores / workers)")
      ->check(command_line::PositiveInteger());
  cmd->add_option("--state-dir", o->state_dir,
                  "the master's state directory (default: a new folder under /tmp)");
  cmd->add_option("--log-level", o->log_level, "log level of the master and workers")
      ->capture_default_str();
  cmd->add_flag("--json", o->service.json, "print the result as JSON");
  cmd->add_flag("--zero-cost", o->zero_cost, "workers use the synthetic evaluator (testing)")
      ->group("");
  cmd->add_option("--master-binary", o->master_binary,
                  "the master executable to start instead of shepherd-master (testing: "
                  "shepherd-master-testing, whose jobs run the synthetic engine)")
      ->group("");
  cmd->callback([o] {
    const proto::JobSpec spec = LoadJobOrExit(o->job_file);
    const std::string master_bin =
        o->master_binary.empty() ? FindBinary("shepherd-master", "master") : o->master_binary;
    const std::string worker_bin = FindBinary("shepherd-worker", "worker");
    // The embedded master is open (loopback only, docs/security.md): its workers must not
    // pick up CURVE keys meant for another master from the environment.
    unsetenv("SHEPHERD_CURVE_MASTER_KEY");
    unsetenv("SHEPHERD_CURVE_KEY");
    if (o->state_dir.empty()) {
      o->state_dir = (fs::temp_directory_path() /
                      absl::StrCat("shepherd-run-", getpid(), "-",
                                   std::chrono::system_clock::now().time_since_epoch().count()))
                         .string();
    }
    std::error_code ec;
    fs::create_directories(o->state_dir, ec);
    fs::path endpoints = fs::path(o->state_dir) / "master.endpoints";
    fs::remove(endpoints, ec);
    std::vector<Subprocess> children;
    children.reserve(1 + static_cast<std::size_t>(std::max(0, o->workers)));  // `master` stays valid
    std::vector<std::string> master_args = {master_bin, "--listen", "tcp://127.0.0.1:*",
                                            "--status", "tcp://127.0.0.1:*", "--state-dir",
                                            o->state_dir, "--log-level", o->log_level};
    // From the first child on, an interrupt stops the children too (StopChildrenAndExit).
    std::signal(SIGINT, StopChildrenAndExit);
    std::signal(SIGTERM, StopChildrenAndExit);
    children.push_back(Spawn(master_args));
    Track(children.back());
    Subprocess& master = children.front();
    std::string listen;
    for (int waited = 0; listen.empty(); waited += 20) {
      std::ifstream in(endpoints);
      std::string a, b;
      if (in >> a >> b) listen = a;
      if (listen.empty() && (!master.Running() || waited > 10000)) {
        children.clear();
        ExitWithError(absl::StrCat("the master did not start (state directory ", o->state_dir,
                                   ")"));
      }
      if (listen.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = o->threads > 0 ? o->threads : std::max(1, cores / o->workers);
    for (int w = 0; w < o->workers; ++w) {
      std::vector<std::string> args = {worker_bin, "--master", listen, "--threads",
                                       std::to_string(threads), "--log-level", o->log_level};
      if (o->zero_cost) args.push_back("--zero-cost");
      children.push_back(Spawn(args));
      Track(children.back());
    }
    proto::JobResult result;
    try {
      client::Client client(listen, 5000);
      const std::uint64_t job = ValueOrExit(client.Submit(spec)).job_id();
      WatchJob(client, job, false);
      result = ValueOrExit(client.Result(job));
    } catch (...) {
      StopAll(children);
      throw;
    }
    std::signal(SIGINT, SIG_IGN);  // stopping them already
    std::signal(SIGTERM, SIG_IGN);
    StopAll(children);
    PrintResult(result, o->service.json);
    if (result.status().state() != proto::JOB_DONE) {
      ExitWithError(absl::StrCat("job ", result.status().job_id(), " ended ",
                                 JobStateName(result.status().state()),
                                 result.status().error().empty() ? "" : ": ",
                                 result.status().error()));
    }
  });
}

}  // namespace shepherd::cli
