// The master's scheduler on its own: queues x worker credit -> batches, with no sockets, no
// threads and no clock (replaces the sleep-based dispatch test).
#include "src/scheduler.h"

#include <map>
#include <set>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/wire/wire.h"

namespace shepherd::service {
namespace {

Worker MakeWorker(const std::string& identity, int threads, std::int64_t credit) {
  Worker w;
  w.identity = identity;
  w.info.set_worker_id(identity);
  w.info.set_threads(threads);
  w.credit = credit;
  return w;
}

// A job whose engine handed out evaluations first_id .. first_id + n - 1.
JobQueue MakeJob(std::uint64_t job_id, std::uint64_t first_id, int n) {
  JobQueue job;
  job.job_id = job_id;
  job.simulation.set_physics_substeps(3);
  for (int i = 0; i < n; ++i) {
    engine::EvaluationTask t;
    t.id = first_id + static_cast<std::uint64_t>(i);
    t.candidate = t.id / 2;
    t.controller = "c" + std::to_string(t.id);
    t.instance = "scenario";
    t.seed = 1000 + t.id;
    job.Add(std::move(t));
  }
  return job;
}

struct Sent {
  std::string worker;
  proto::EvaluationBatch batch;
};

// Records the batches; refuses every send to the workers in `refuse`.
class RecordingSink : public BatchSink {
 public:
  bool SendBatch(Worker& w, proto::Envelope& e) override {
    ++attempts;
    if (refuse.count(w.identity)) return false;
    sent.push_back({w.identity, e.evaluation_batch()});
    return true;
  }
  std::map<std::string, int> EvaluationsPerWorker() const {
    std::map<std::string, int> n;
    for (const Sent& s : sent) n[s.worker] += s.batch.evaluations_size();
    return n;
  }
  std::set<std::string> refuse;
  std::vector<Sent> sent;
  int attempts = 0;
};

TEST(SchedulerTest, EveryBatchCarriesItsJobsScenarioText) {
  Worker a = MakeWorker("worker-a", 1, 8), b = MakeWorker("worker-b", 1, 8);
  JobQueue with_file = MakeJob(7, 1, 4);
  with_file.scenario_text = "name: \"pens\"";
  JobQueue named = MakeJob(8, 11, 4);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&with_file, &named}, {&a, &b}, sink);
  ASSERT_FALSE(sink.sent.empty());
  for (const Sent& s : sink.sent) {
    EXPECT_EQ(s.batch.scenario_text(), s.batch.job_id() == 7u ? "name: \"pens\"" : "");
  }
}

TEST(SchedulerTest, AGenerationIsSplitOverTwoIdleWorkers) {
  // 4 evaluations, two one-thread workers with 8 credits each: either could take the whole
  // generation, but each gets 2, so that both run.
  Worker a = MakeWorker("worker-a", 1, 8), b = MakeWorker("worker-b", 1, 8);
  JobQueue job = MakeJob(7, 1, 4);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&job}, {&a, &b}, sink);
  EXPECT_EQ(sink.EvaluationsPerWorker(), (std::map<std::string, int>{{"worker-a", 2},
                                                                     {"worker-b", 2}}));
  EXPECT_EQ(a.credit, 6);
  EXPECT_EQ(b.credit, 6);
  EXPECT_EQ(a.in_flight.size(), 2u);
  EXPECT_EQ(b.in_flight.size(), 2u);
  EXPECT_EQ(job.in_flight, 4);
  EXPECT_EQ(job.dispatched, 4);
  EXPECT_EQ(job.NextQueued(), nullptr);
  // The first round starts at worker-a: it gets ids 1 and 3, worker-b 2 and 4.
  ASSERT_EQ(sink.sent.size(), 2u);
  for (const Sent& s : sink.sent) {
    EXPECT_EQ(s.batch.job_id(), 7u);
    EXPECT_EQ(s.batch.simulation().physics_substeps(), 3);
    const std::uint64_t first = s.worker == "worker-a" ? 1 : 2;
    ASSERT_EQ(s.batch.evaluations_size(), 2);
    EXPECT_EQ(s.batch.evaluations(0).evaluation_id(), first);
    EXPECT_EQ(s.batch.evaluations(1).evaluation_id(), first + 2);
    EXPECT_EQ(s.batch.evaluations(0).seed(), 1000 + first);
    EXPECT_EQ(s.batch.evaluations(0).controller(), "c" + std::to_string(first));
    EXPECT_EQ(job.outstanding.at(first).worker, s.worker);
  }
}

TEST(SchedulerTest, TenGenerationsAreEachSplitTwoAndTwo) {
  // What the old end-to-end dispatch test checked: a job of 10 generations of 4, each
  // dispatched when both workers are idle (the previous one came back), goes 2 + 2.
  Worker a = MakeWorker("worker-a", 1, 8), b = MakeWorker("worker-b", 1, 8);
  Scheduler scheduler(256);
  for (int g = 0; g < 10; ++g) {
    JobQueue job = MakeJob(1, 4 * g + 1, 4);
    RecordingSink sink;
    scheduler.Dispatch({&job}, {&a, &b}, sink);
    EXPECT_EQ(sink.EvaluationsPerWorker(),
              (std::map<std::string, int>{{"worker-a", 2}, {"worker-b", 2}}))
        << "generation " << g;
    for (Worker* w : {&a, &b}) {  // the results come back with the credit
      w->credit += static_cast<std::int64_t>(w->in_flight.size());
      w->in_flight.clear();
    }
  }
}

TEST(SchedulerTest, TheWorkerWithFewestInFlightPerThreadIsServedFirst) {
  // a: 4 threads holding 2 (0.5 a thread); b: 1 thread holding 1 (1 a thread).
  Worker a = MakeWorker("a", 4, 10), b = MakeWorker("b", 1, 10);
  a.in_flight = {{9, 100}, {9, 101}};
  b.in_flight = {{9, 102}};
  JobQueue job = MakeJob(1, 1, 4);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&job}, {&a, &b}, sink);
  // a takes evaluations until it holds 4 on 4 threads (1 a thread, tied with b: a is first in
  // the order, and keeps the tie); at 5 on 4 threads it is more loaded than b: b gets the 4th.
  // (Counting evaluations instead of evaluations per thread would serve b first.)
  EXPECT_EQ(sink.EvaluationsPerWorker(), (std::map<std::string, int>{{"a", 3}, {"b", 1}}));
  for (std::uint64_t id : {1, 2, 3}) EXPECT_EQ(job.outstanding.at(id).worker, "a");
  EXPECT_EQ(job.outstanding.at(4).worker, "b");
}

TEST(SchedulerTest, TiesRotateTheStartingWorkerEveryRound) {
  Worker a = MakeWorker("a", 1, 10), b = MakeWorker("b", 1, 10);
  Scheduler scheduler(256);
  std::vector<std::string> first;
  for (int round = 0; round < 3; ++round) {
    JobQueue job = MakeJob(1, 10 * round + 1, 1);
    RecordingSink sink;
    scheduler.Dispatch({&job}, {&a, &b}, sink);
    ASSERT_EQ(sink.sent.size(), 1u);
    first.push_back(sink.sent[0].worker);
    a.in_flight.clear();
    b.in_flight.clear();
  }
  EXPECT_EQ(first, (std::vector<std::string>{"a", "b", "a"}));
}

TEST(SchedulerTest, TheJobWithFewestInFlightIsServedFirst) {
  JobQueue busy = MakeJob(1, 1, 4), idle = MakeJob(2, 100, 4);
  busy.in_flight = 3;  // three of its evaluations already run elsewhere
  Worker w = MakeWorker("w", 1, 5);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&busy, &idle}, {&w}, sink);
  // idle first until it has 3 in flight too; then ties go to the lower job id, alternately.
  std::map<std::uint64_t, int> per_job;
  for (const Sent& s : sink.sent) per_job[s.batch.job_id()] += s.batch.evaluations_size();
  EXPECT_EQ(per_job, (std::map<std::uint64_t, int>{{1, 1}, {2, 4}}));
  EXPECT_EQ(w.credit, 0);
}

TEST(SchedulerTest, BatchesAreCutAtMaxBatchWithIncreasingIds) {
  Worker w = MakeWorker("w", 1, 100);
  JobQueue job = MakeJob(1, 1, 5);
  Scheduler scheduler(2);
  RecordingSink sink;
  scheduler.Dispatch({&job}, {&w}, sink);
  ASSERT_EQ(sink.sent.size(), 3u);
  std::vector<int> sizes;
  std::vector<std::uint64_t> ids;
  for (const Sent& s : sink.sent) {
    sizes.push_back(s.batch.evaluations_size());
    ids.push_back(s.batch.batch_id());
  }
  EXPECT_EQ(sizes, (std::vector<int>{2, 2, 1}));
  EXPECT_EQ(ids, (std::vector<std::uint64_t>{1, 2, 3}));
}

TEST(SchedulerTest, CreditBoundsWhatIsHandedOut) {
  Worker w = MakeWorker("w", 8, 3);
  JobQueue job = MakeJob(1, 1, 10);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&job}, {&w}, sink);
  EXPECT_EQ(sink.EvaluationsPerWorker(), (std::map<std::string, int>{{"w", 3}}));
  EXPECT_EQ(w.credit, 0);
  ASSERT_NE(job.NextQueued(), nullptr);
  EXPECT_EQ(job.NextQueued()->task.id, 4u);
  // No credit left: nothing is sent, nothing changes.
  RecordingSink none;
  scheduler.Dispatch({&job}, {&w}, none);
  EXPECT_EQ(none.attempts, 0);
  EXPECT_EQ(job.in_flight, 3);
}

TEST(SchedulerTest, AFailedSendGivesTheBatchBackAndBlocksTheWorkerForTheRound) {
  Worker a = MakeWorker("a", 1, 2), b = MakeWorker("b", 1, 10);
  JobQueue job = MakeJob(1, 1, 4);
  Scheduler scheduler(2);  // a's batch is full (and sent) after two evaluations
  RecordingSink sink;
  sink.refuse = {"a"};
  scheduler.Dispatch({&job}, {&a, &b}, sink);
  // a's batch came back to the front of the queue, in order, and went to b.
  EXPECT_EQ(sink.EvaluationsPerWorker(), (std::map<std::string, int>{{"b", 4}}));
  EXPECT_EQ(a.credit, 2);
  EXPECT_TRUE(a.in_flight.empty());
  EXPECT_EQ(job.in_flight, 4);
  EXPECT_EQ(job.dispatched, 4);
  std::vector<std::uint64_t> order;
  for (const Sent& s : sink.sent) {
    for (const proto::Evaluation& e : s.batch.evaluations()) order.push_back(e.evaluation_id());
  }
  EXPECT_EQ(order.size(), 4u);
  for (std::uint64_t id = 1; id <= 4; ++id) EXPECT_EQ(job.outstanding.at(id).worker, "b");
}

TEST(SchedulerTest, StaleQueueEntriesAreSkipped) {
  JobQueue job = MakeJob(1, 1, 3);
  job.outstanding.erase(1);             // journaled meanwhile
  job.outstanding.at(2).worker = "x";   // running elsewhere
  Worker w = MakeWorker("w", 1, 10);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&job}, {&w}, sink);
  ASSERT_EQ(sink.sent.size(), 1u);
  ASSERT_EQ(sink.sent[0].batch.evaluations_size(), 1);
  EXPECT_EQ(sink.sent[0].batch.evaluations(0).evaluation_id(), 3u);
}

TEST(SchedulerTest, UnassignPutsAnEvaluationBackAtTheFront) {
  JobQueue job = MakeJob(1, 1, 2);
  Worker w = MakeWorker("w", 1, 1);
  Scheduler scheduler(256);
  RecordingSink sink;
  scheduler.Dispatch({&job}, {&w}, sink);
  EXPECT_FALSE(job.Unassign(1, "someone-else"));
  EXPECT_TRUE(job.Unassign(1, "w"));
  EXPECT_EQ(job.in_flight, 0);
  ASSERT_NE(job.NextQueued(), nullptr);
  EXPECT_EQ(job.NextQueued()->task.id, 1u);
}

TEST(SchedulerTest, ARepeatedControllerIsLeftOutOnlyForWorkersThatRestoreIt) {
  // Candidates 0, 1, 1, 2, 2, 3 (ids 1-6 of MakeJob with pairs made equal): a worker that said
  // repeated_controllers gets each run of equal controllers once; an older worker every one.
  for (bool repeated : {true, false}) {
    Worker a = MakeWorker("worker-a", 1, 16);
    a.repeated_controllers = repeated;
    JobQueue job = MakeJob(7, 1, 6);
    for (auto& [id, o] : job.outstanding) o.task.controller = "c" + std::to_string(id / 2);
    Scheduler scheduler(256);
    RecordingSink sink;
    scheduler.Dispatch({&job}, {&a}, sink);
    ASSERT_EQ(sink.sent.size(), 1u);
    proto::EvaluationBatch batch = sink.sent[0].batch;
    std::vector<bool> left_out;
    for (const proto::Evaluation& ev : batch.evaluations()) {
      left_out.push_back(ev.same_controller());
      EXPECT_EQ(ev.controller().empty(), ev.same_controller());
    }
    const std::vector<bool> expected =
        repeated ? std::vector<bool>{false, false, true, false, true, false}
                 : std::vector<bool>(6, false);
    EXPECT_EQ(left_out, expected);
    ASSERT_TRUE(wire::RestoreControllers(batch).ok());
    for (const proto::Evaluation& ev : batch.evaluations()) {
      EXPECT_EQ(ev.controller(), "c" + std::to_string(ev.evaluation_id() / 2));
      EXPECT_FALSE(ev.same_controller());
    }
  }
}

TEST(SchedulerTest, ABatchStartingWithALeftOutControllerIsRefused) {
  proto::EvaluationBatch batch;
  batch.add_evaluations()->set_same_controller(true);
  EXPECT_FALSE(wire::RestoreControllers(batch).ok());
  EXPECT_TRUE(batch.evaluations(0).same_controller());
}

}  // namespace
}  // namespace shepherd::service
