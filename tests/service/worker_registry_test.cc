// The master's worker registry on a manual clock: liveness, heartbeats, credit, reconnects —
// deterministic, without sockets or sleeps.
#include "src/worker_registry.h"

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/common/clock.h"

namespace shepherd::service {
namespace {

proto::Hello MakeHello(const std::string& worker_id, int threads, int slots) {
  proto::Hello h;
  h.set_worker_id(worker_id);
  h.set_hostname("host");
  h.set_threads(threads);
  h.set_slots(slots);
  return h;
}

std::vector<std::string> Ids(const std::vector<Worker*>& workers) {
  std::vector<std::string> ids;
  for (const Worker* w : workers) ids.push_back(w->identity);
  return ids;
}

TEST(WorkerRegistryTest, AWorkerSilentPastTheDeadlineIsDeadNotBefore) {
  ManualClock clock(5000);
  WorkerRegistry registry(/*heartbeat_interval_ms=*/100, /*liveness=*/3);
  registry.Add("id-a", MakeHello("a", 2, 4), clock.NowMillis(), clock.UnixMillis());
  EXPECT_EQ(registry.deadline_ms(), 300);
  clock.Advance(300);  // exactly the deadline: still alive
  EXPECT_TRUE(registry.Silent(clock.NowMillis()).empty());
  clock.Advance(1);
  EXPECT_EQ(registry.Silent(clock.NowMillis()), std::vector<std::string>{"id-a"});
}

TEST(WorkerRegistryTest, HearingFromAWorkerKeepsItAlive) {
  ManualClock clock;
  WorkerRegistry registry(100, 3);
  registry.Add("id-a", MakeHello("a", 1, 1), clock.NowMillis(), clock.UnixMillis());
  registry.Add("id-b", MakeHello("b", 1, 1), clock.NowMillis(), clock.UnixMillis());
  for (int i = 0; i < 10; ++i) {
    clock.Advance(250);
    registry.Find("id-a")->last_seen_ms = clock.NowMillis();  // what the router does
    if (i == 0) {
      EXPECT_TRUE(registry.Silent(clock.NowMillis()).empty());
    }
  }
  EXPECT_EQ(registry.Silent(clock.NowMillis()), std::vector<std::string>{"id-b"});
}

TEST(WorkerRegistryTest, HeartbeatsAreDueAnIntervalAfterTheLastSend) {
  ManualClock clock;
  WorkerRegistry registry(100, 3);
  Worker& a = registry.Add("id-a", MakeHello("a", 1, 1), clock.NowMillis(), clock.UnixMillis());
  Worker& b = registry.Add("id-b", MakeHello("b", 1, 1), clock.NowMillis(), clock.UnixMillis());
  a.last_sent_ms = b.last_sent_ms = clock.NowMillis();
  clock.Advance(99);
  EXPECT_TRUE(registry.HeartbeatDue(clock.NowMillis()).empty());
  b.last_sent_ms = clock.NowMillis();  // b was sent a batch
  clock.Advance(1);
  EXPECT_EQ(Ids(registry.HeartbeatDue(clock.NowMillis())), std::vector<std::string>{"id-a"});
  clock.Advance(99);
  EXPECT_EQ(Ids(registry.HeartbeatDue(clock.NowMillis())),
            (std::vector<std::string>{"id-a", "id-b"}));
}

TEST(WorkerRegistryTest, NextDueIsTheEarliestHeartbeatOrDeadline) {
  ManualClock clock(1000);
  WorkerRegistry registry(100, 3);
  EXPECT_EQ(registry.NextDue(5000), 5000);  // no worker: nothing due
  Worker& a = registry.Add("id-a", MakeHello("a", 1, 1), clock.NowMillis(), clock.UnixMillis());
  a.last_sent_ms = 1050;
  EXPECT_EQ(registry.NextDue(5000), 1150);  // the heartbeat
  a.last_sent_ms = 2000;
  EXPECT_EQ(registry.NextDue(5000), 1301);  // the first ms past the deadline
  EXPECT_EQ(registry.NextDue(1200), 1200);
}

TEST(WorkerRegistryTest, CreditIsClampedAndTheHelloSetsIt) {
  ManualClock clock;
  WorkerRegistry registry(100, 3);
  Worker& w = registry.Add("id", MakeHello("w", 4, 6), clock.NowMillis(), clock.UnixMillis());
  EXPECT_EQ(w.credit, 6);
  WorkerRegistry::AddCredit(w, -10);
  EXPECT_EQ(w.credit, 0);
  WorkerRegistry::AddCredit(w, kMaxCredit + 5);
  EXPECT_EQ(w.credit, kMaxCredit);
  Worker& big =
      registry.Add("id2", MakeHello("w2", 1, 1 << 30), clock.NowMillis(), clock.UnixMillis());
  EXPECT_EQ(big.credit, kMaxCredit);
}

TEST(WorkerRegistryTest, AHelloReplacesTheSameConnectionOrTheSameWorker) {
  ManualClock clock;
  WorkerRegistry registry(100, 3);
  registry.Add("conn-1", MakeHello("alpha", 1, 1), 0, 0);
  registry.Add("conn-2", MakeHello("beta", 1, 1), 0, 0);
  EXPECT_EQ(registry.Replaced("conn-3", "alpha"), std::vector<std::string>{"conn-1"});
  EXPECT_EQ(registry.Replaced("conn-2", "gamma"), std::vector<std::string>{"conn-2"});
  EXPECT_TRUE(registry.Replaced("conn-3", "gamma").empty());
  registry.Erase("conn-1");
  EXPECT_EQ(registry.Find("conn-1"), nullptr);
  EXPECT_EQ(registry.size(), 1u);
}

TEST(WorkerRegistryTest, InfoShowsInFlightAndSilenceOnTheClock) {
  ManualClock clock(0, /*start_unix_millis=*/1700000000000);
  WorkerRegistry registry(100, 3);
  Worker& w = registry.Add("id", MakeHello("w", 2, 1), clock.NowMillis(), clock.UnixMillis());
  w.in_flight = {{1, 1}, {1, 2}, {2, 1}};
  clock.Advance(42);
  proto::WorkerInfo info = WorkerRegistry::InfoOf(w, clock.NowMillis());
  EXPECT_EQ(info.worker_id(), "w");
  EXPECT_EQ(info.threads(), 2);
  EXPECT_EQ(info.in_flight(), 3);
  EXPECT_EQ(info.last_seen_ms_ago(), 42);
  EXPECT_EQ(info.connected_unix_ms(), 1700000000000);
  registry.ForgetJob(1);
  EXPECT_EQ(w.in_flight, (absl::btree_set<std::pair<std::uint64_t, std::uint64_t>>{{2, 1}}));
}

}  // namespace
}  // namespace shepherd::service
