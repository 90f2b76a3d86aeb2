// SIGINT stops every long-running command within about a second with a clear exit:
// 130 (`shepherd run`, which also stops the master and workers it started), 1 or 3 (a command
// that reports that it was stopped), or the default action's death by SIGINT (the shell's 130)
// for commands that keep nothing open; shepherd-master checkpoints and exits 0. Real binaries.
#include <dirent.h>

#include <fstream>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string TempDir(const std::string& name) { return UniqueTempDir("int-" + name); }

// The processes whose command line mentions `text` (the children of `shepherd run`).
int ProcessesMentioning(const std::string& text) {
  int found = 0;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return -1;
  while (dirent* e = readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(text) != std::string::npos) ++found;
  }
  closedir(proc);
  return found;
}

struct Stopped {
  int code = 999;
  double seconds = 0;
};

// Starts `args`, lets it work for `after`, sends SIGINT and waits (at most 10 s).
Stopped InterruptAfter(std::vector<std::string> args, std::chrono::milliseconds after,
                       const std::string& log) {
  Process p(std::move(args), log);
  std::this_thread::sleep_for(after);
  EXPECT_TRUE(p.Running()) << "ended before the interrupt; see " << log;
  const auto sent = Clock::now();
  p.Kill(SIGINT);
  Stopped s;
  s.code = p.Wait(10000ms);
  s.seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  return s;
}

// About one second is promised; the margin covers a loaded 2-core machine.
constexpr double kWithin = 2.5;

bool ClearExit(int code) { return code == 130 || code == 1 || code == 3 || code == -SIGINT; }

TEST(InterruptE2eTest, EveryLongCommandStopsOnSigint) {
  const std::string dir = TempDir("commands");
  const std::string cli = CliBinary();
  struct Case {
    std::string name;
    std::vector<std::string> args;
  } cases[] = {
      {"simulate", {cli, "simulate", "--scenario", "herding-c2", "--seeds", "1-100000"}},
      {"design", {cli, "design", "--method", "evocmy", "--scenario", "herding-c2", "--budget",
                  "100000", "--seed", "1"}},
      {"experiment", {cli, "experiment", SourceDir() + "/configs/experiments/quick.txtpb", "--out",
                      dir + "/experiment"}},
  };
  for (const Case& c : cases) {
    const Stopped s = InterruptAfter(c.args, 1500ms, dir + "/" + c.name + ".log");
    EXPECT_TRUE(ClearExit(s.code)) << c.name << " exited " << s.code;
    EXPECT_LT(s.seconds, kWithin) << c.name;
  }
}

// Old code: SIGINT ended `shepherd run` alone; its master and worker kept running.
TEST(InterruptE2eTest, RunStopsItsMasterAndWorkersAndExits130) {
  const std::string dir = TempDir("run");
  const std::string state = dir + "/state";
  const Stopped s = InterruptAfter({CliBinary(), "run", SourceDir() + "/configs/jobs/quick.txtpb",
                                    "--workers", "1", "--threads", "1", "--state-dir", state},
                                   2500ms, dir + "/run.log");
  EXPECT_EQ(s.code, 130) << ReadAll(dir + "/run.log");
  EXPECT_LT(s.seconds, kWithin);
  EXPECT_EQ(ProcessesMentioning(state), 0) << "a child of `shepherd run` is still running";
  EXPECT_NE(ReadAll(dir + "/run.log").find("interrupted"), std::string::npos);
}

TEST(InterruptE2eTest, WatchAndTheMasterStopOnSigint) {
  const std::string dir = TempDir("watch");
  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
  auto worker = StartWorker(ep.listen, 1, dir + "/worker.log");
  std::ofstream(dir + "/job.txtpb") << "method: METHOD_EVOCMY\nscenario: \"herding-c2\"\n"
                                       "budget: 100000\nseed: 2\n";
  CommandResult submit = RunCli("submit " + dir + "/job.txtpb --master " + ep.listen);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const Stopped w = InterruptAfter({CliBinary(), "watch", "1", "--master", ep.listen}, 1500ms,
                                   dir + "/watch.log");
  EXPECT_TRUE(ClearExit(w.code)) << "watch exited " << w.code;
  EXPECT_LT(w.seconds, kWithin);
  const auto sent = Clock::now();
  master->Kill(SIGINT);
  EXPECT_EQ(master->Wait(10000ms), 0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), kWithin);
  worker->Kill(SIGINT);
  EXPECT_EQ(worker->Wait(10000ms), 0);
}

}  // namespace
}  // namespace shepherd::e2e
