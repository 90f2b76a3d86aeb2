// CURVE with the real binaries (docs/security.md): keys made by `shepherd keygen`, a
// shepherd-master with --curve-secret-key/--curve-allowed-dir, a shepherd-worker and the client
// commands (submit, watch, jobs) with allowed, unknown, bad and no keys.
#include <fstream>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

using namespace std::chrono_literals;

std::string TempDir(const std::string& name) { return UniqueTempDir("curve-e2e-" + name); }

int Lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

const char* kJob = R"(name: "curve-e2e-job"
method: METHOD_EVOCMY
scenario: "herding-c2"
budget: 400
seed: 3
)";

TEST(CurveE2eTest, KeygenMasterWorkerAndClients) {
  const std::string dir = TempDir("all");
  const std::string keys = dir + "/keys";
  const std::string allowed = dir + "/allowed";
  for (const char* name : {"master", "worker", "alice", "mallory"}) {
    CommandResult r = RunCli(std::string("keygen --out ") + keys + " --name " + name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(keys + "/" + name + ".key"));
    EXPECT_TRUE(std::filesystem::exists(keys + "/" + name + ".pub"));
  }
  // No silent overwrite; a clear line instead.
  const std::string before = ReadAll(keys + "/alice.key");
  CommandResult again = RunCli("keygen --out " + keys + " --name alice");
  EXPECT_NE(again.exit_code, 0);
  EXPECT_EQ(Lines(again.output), 1) << again.output;
  EXPECT_NE(again.output.find("exists (give --force"), std::string::npos) << again.output;
  EXPECT_EQ(ReadAll(keys + "/alice.key"), before);
  std::filesystem::create_directories(allowed);
  std::filesystem::copy_file(keys + "/worker.pub", allowed + "/worker.pub");
  std::filesystem::copy_file(keys + "/alice.pub", allowed + "/alice.pub");

  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep,
                            {"--curve-secret-key", keys + "/master.key", "--curve-allowed-dir",
                             allowed},
                            SyntheticMasterBinary());
  ASSERT_FALSE(ep.listen.empty());
  auto worker = StartWorker(ep.listen, 2, dir + "/worker.log",
                            {"--zero-cost", "--curve-master-key", keys + "/master.pub",
                             "--curve-key", keys + "/worker.key"});
  std::ofstream(dir + "/job.txtpb") << kJob;
  const std::string m = " --master " + ep.listen + " --timeout-ms 1000";
  const std::string as_alice =
      m + " --curve-master-key " + keys + "/master.pub --curve-key " + keys + "/alice.key";

  // Refused: no key, an unknown key; nothing is submitted.
  CommandResult plain = RunCli("submit " + dir + "/job.txtpb" + m);
  EXPECT_NE(plain.exit_code, 0);
  EXPECT_EQ(Lines(plain.output), 1) << plain.output;
  EXPECT_NE(plain.output.find("--curve-master-key"), std::string::npos) << plain.output;
  CommandResult unknown = RunCli("submit " + dir + "/job.txtpb" + m + " --curve-master-key " +
                                 keys + "/master.pub --curve-key " + keys + "/mallory.key");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("refused this peer's CURVE key"), std::string::npos)
      << unknown.output;
  // A bad key file: one line naming it.
  CommandResult bad = RunCli("jobs" + m + " --curve-master-key " + keys +
                             "/master.pub --curve-key " + keys + "/alice.pub");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(Lines(bad.output), 1) << bad.output;
  EXPECT_NE(bad.output.find(keys + "/alice.pub: no secret-key line"), std::string::npos)
      << bad.output;

  // Allowed: submit and watch (the status socket with CURVE) to the end.
  CommandResult empty = RunCli("jobs --json" + as_alice);
  ASSERT_EQ(empty.exit_code, 0) << empty.output;
  EXPECT_EQ(empty.output.find("curve-e2e-job"), std::string::npos) << empty.output;
  CommandResult submit = RunCli("submit " + dir + "/job.txtpb" + as_alice);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::string job = Trim(submit.output);
  EXPECT_EQ(job, "1");  // the refused submits made no job
  CommandResult watch = RunCli("watch " + job + as_alice);
  EXPECT_EQ(watch.exit_code, 0) << watch.output;
  EXPECT_NE(watch.output.find("400/400"), std::string::npos) << watch.output;
  EXPECT_NE(watch.output.find("done"), std::string::npos) << watch.output;
  CommandResult jobs = RunCli("jobs --json" + as_alice);
  ASSERT_EQ(jobs.exit_code, 0) << jobs.output;
  EXPECT_EQ(Lines(jobs.output), 1) << jobs.output;  // one job: the allowed client's
  // A longer job: `watch --json` prints the status events it receives over CURVE (progress at
  // most every 250 ms); without them it would only poll every 3 s.
  std::string longer = kJob;
  longer.replace(longer.find("budget: 400"), 11, "budget: 150000");
  std::ofstream(dir + "/long.txtpb") << longer;
  CommandResult second = RunCli("submit " + dir + "/long.txtpb" + as_alice);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  CommandResult events = RunCli("watch --json " + Trim(second.output) + as_alice);
  EXPECT_EQ(events.exit_code, 0) << events.output;
  EXPECT_GE(Lines(events.output), 4) << events.output;  // polling alone: one every 3 s
  std::printf("watch printed %d events in %.2f s\n", Lines(events.output), events.seconds);
  EXPECT_NE(events.output.find("\"state\":\"JOB_DONE\""), std::string::npos) << events.output;

  master->Kill(SIGTERM);
  EXPECT_EQ(master->Wait(), 0);
  const std::string log = ReadAll(dir + "/state/master.log");
  EXPECT_NE(log.find("master: CURVE on; 2 allowed key(s)"), std::string::npos) << log;
  EXPECT_NE(log.find("refused 127.0.0.1: its CURVE public key"), std::string::npos) << log;
  EXPECT_NE(log.find("does not speak CURVE"), std::string::npos) << log;
}

// Roles: a key in allowed/workers/ only runs as a worker, one in allowed/clients/ only acts as a
// client; a worker started with a client key exits with one clear line.
TEST(CurveE2eTest, KeysInWorkersAndClientsFoldersKeepTheirRoles) {
  const std::string dir = TempDir("roles");
  const std::string keys = dir + "/keys";
  const std::string allowed = dir + "/allowed";
  for (const char* name : {"master", "node", "carol"}) {
    ASSERT_EQ(RunCli(std::string("keygen --out ") + keys + " --name " + name).exit_code, 0);
  }
  std::filesystem::create_directories(allowed + "/workers");
  std::filesystem::create_directories(allowed + "/clients");
  std::filesystem::copy_file(keys + "/node.pub", allowed + "/workers/node.pub");
  std::filesystem::copy_file(keys + "/carol.pub", allowed + "/clients/carol.pub");
  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep,
                            {"--curve-secret-key", keys + "/master.key", "--curve-allowed-dir",
                             allowed},
                            SyntheticMasterBinary());
  ASSERT_FALSE(ep.listen.empty());
  const std::string curve = " --curve-master-key " + keys + "/master.pub --curve-key " + keys;
  auto node = StartWorker(ep.listen, 2, dir + "/node.log",
                          {"--zero-cost", "--curve-master-key", keys + "/master.pub",
                           "--curve-key", keys + "/node.key"});
  std::ofstream(dir + "/job.txtpb") << kJob;
  const std::string m = " --master " + ep.listen + " --timeout-ms 2000";

  CommandResult as_worker = RunCli("submit " + dir + "/job.txtpb" + m + curve + "/node.key");
  EXPECT_NE(as_worker.exit_code, 0);
  EXPECT_EQ(Lines(as_worker.output), 1) << as_worker.output;
  EXPECT_NE(as_worker.output.find("'node' is a worker key"), std::string::npos) << as_worker.output;

  CommandResult submit = RunCli("submit " + dir + "/job.txtpb" + m + curve + "/carol.key");
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  EXPECT_EQ(Trim(submit.output), "1");
  CommandResult watch = RunCli("watch " + Trim(submit.output) + m + curve + "/carol.key");
  EXPECT_EQ(watch.exit_code, 0) << watch.output;
  EXPECT_NE(watch.output.find("400/400"), std::string::npos) << watch.output;

  auto impostor = StartWorker(ep.listen, 1, dir + "/impostor.log",
                              {"--zero-cost", "--curve-master-key", keys + "/master.pub",
                               "--curve-key", keys + "/carol.key"});
  EXPECT_EQ(impostor->Wait(10000ms), 1) << ReadAll(dir + "/impostor.log");
  const std::string said = ReadAll(dir + "/impostor.log");
  EXPECT_NE(said.find("shepherd-worker: the master at " + ep.listen +
                      " refuses this worker: 'carol' is a client key"),
            std::string::npos)
      << said;
  master->Kill(SIGTERM);
  EXPECT_EQ(master->Wait(), 0);
}

TEST(CurveE2eTest, MasterWithBadKeysDoesNotStart) {
  const std::string dir = TempDir("bad");
  ASSERT_EQ(RunCli("keygen --out " + dir + " --name master").exit_code, 0);
  std::filesystem::create_directories(dir + "/allowed");
  std::ofstream(dir + "/allowed/junk.pub") << "not a key\n";
  const std::string log = dir + "/master.log";
  Process master({MasterBinary(), "--state-dir", dir + "/state", "--listen", "tcp://127.0.0.1:*",
                  "--status", "tcp://127.0.0.1:*", "--curve-secret-key", dir + "/master.key",
                  "--curve-allowed-dir", dir + "/allowed"},
                 log);
  EXPECT_EQ(master.Wait(), 1);
  EXPECT_NE(ReadAll(log).find("curve.allowed_keys_dir: " + dir + "/allowed/junk.pub:1"),
            std::string::npos)
      << ReadAll(log);
  Process worker({WorkerBinary(), "--master", "tcp://127.0.0.1:1", "--curve-master-key",
                  dir + "/master.pub"},
                 dir + "/worker.log");
  EXPECT_EQ(worker.Wait(), 1);
  EXPECT_NE(ReadAll(dir + "/worker.log").find("--curve-key"), std::string::npos);
}

}  // namespace
}  // namespace shepherd::e2e
