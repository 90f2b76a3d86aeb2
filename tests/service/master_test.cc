// The master with workers on threads of this process: results, fairness, bad input.
#include "shepherd/service/master.h"

#include <fstream>
#include <optional>

#include "gtest/gtest.h"
#include "shepherd/service/job_store.h"
#include "shepherd/wire/wire.h"
#include "test_util.h"
#include "zmq.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

std::vector<test::ReferenceEvaluation> StoredEvaluations(const std::string& dir,
                                                         std::uint64_t job) {
  auto store = JobStore::Open(dir + "/jobs.db");
  EXPECT_TRUE(store.ok());
  auto records = (*store)->LoadEvaluations(job);
  EXPECT_TRUE(records.ok());
  std::vector<test::ReferenceEvaluation> out;
  for (const EvaluationRecord& r : *records) {
    out.push_back({r.evaluation_id, r.candidate, r.seed, r.cost});
  }
  return out;
}

void ExpectSameAsInProcess(int workers, std::uint64_t shuffle) {
  const proto::JobSpec spec = test::SyntheticJob(300, 77);
  const test::ReferenceRun reference = test::RunInProcess(SyntheticEngineFactory(), spec, 9);
  const std::string dir = test::TempDir("master");
  std::uint64_t job = 0;
  proto::JobStatus final_status;
  {
    test::MasterThread master(test::FastMasterOptions(dir));
    std::vector<std::unique_ptr<test::WorkerThread>> pool;
    for (int w = 0; w < workers; ++w) {
      pool.push_back(std::make_unique<test::WorkerThread>(
          test::FastWorkerOptions(master.endpoint(), 2, shuffle + static_cast<std::uint64_t>(w))));
    }
    Client client(master.endpoint(), 2000);
    job = test::Submit(client, spec);
    final_status = test::WaitForJob(client, job, 30s);
    proto::Envelope req;
    req.mutable_get_job_result()->set_job_id(job);
    auto result = client.Call(req);
    ASSERT_TRUE(result.ok()) << result.status();
    EXPECT_EQ(result->job_result().best().controller(), reference.best.controller);
    EXPECT_TRUE(std::filesystem::exists(result->job_result().evaluations_csv()));
  }
  EXPECT_EQ(final_status.state(), proto::JOB_DONE);
  EXPECT_EQ(final_status.results(), 300);
  EXPECT_EQ(final_status.best().controller(), reference.best.controller);
  EXPECT_EQ(final_status.best().estimated_cost(), reference.best.estimated_cost);
  EXPECT_EQ(StoredEvaluations(dir, job), reference.evaluations);
}

TEST(MasterTest, OneWorkerGivesTheInProcessResult) { ExpectSameAsInProcess(1, 100); }
TEST(MasterTest, ThreeWorkersGiveTheInProcessResult) { ExpectSameAsInProcess(3, 200); }

// The first worker that names its numeric platform fixes it: one of another platform is
// refused (its Run ends with the reason), one of the same platform or naming none joins.
// A one-thread worker that names `platform` in its Hello.
worker::WorkerOptions PlatformWorker(const std::string& endpoint, const std::string& platform,
                                     std::uint64_t shuffle) {
  worker::WorkerOptions o = test::FastWorkerOptions(endpoint, 1, shuffle);
  o.numeric_platform = platform;
  return o;
}

TEST(MasterTest, WorkersOfAnotherNumericPlatformAreRefused) {
  const proto::JobSpec spec = test::SyntheticJob(120, 21);
  const test::ReferenceRun reference = test::RunInProcess(SyntheticEngineFactory(), spec, 4);
  const std::string dir = test::TempDir("master");
  test::MasterThread master(test::FastMasterOptions(dir));
  auto with_platform = [&](const std::string& platform, std::uint64_t shuffle) {
    return PlatformWorker(master.endpoint(), platform, shuffle);
  };
  test::WorkerThread first(with_platform("glibc 2.36, maths fma, probe 1", 1));
  Client client(master.endpoint(), 2000);
  const std::uint64_t job = test::Submit(client, spec);
  while (first.evaluations_run() < 5) std::this_thread::sleep_for(1ms);
  test::WorkerThread other(with_platform("glibc 2.36, maths sse2, probe 2", 2));
  const std::optional<absl::Status> refused = other.WaitForExit(10s);
  ASSERT_TRUE(refused.has_value()) << "a worker of another platform was not refused";
  EXPECT_EQ(refused->code(), absl::StatusCode::kFailedPrecondition) << *refused;
  EXPECT_NE(refused->message().find("numeric platform 'glibc 2.36, maths sse2, probe 2'"),
            std::string::npos) << *refused;
  EXPECT_EQ(other.evaluations_run(), 0);
  test::WorkerThread same(with_platform("glibc 2.36, maths fma, probe 1", 3));
  test::WorkerThread unnamed(with_platform("", 4));
  const proto::JobStatus s = test::WaitForJob(client, job, 30s);
  EXPECT_EQ(s.state(), proto::JOB_DONE);
  EXPECT_EQ(s.best().controller(), reference.best.controller);
  EXPECT_FALSE(same.WaitForExit(0ms).has_value());
  EXPECT_FALSE(unnamed.WaitForExit(0ms).has_value());
}

// A restarted master resumes an unfinished job on the platform its results came from.
TEST(MasterTest, TheNumericPlatformPinSurvivesARestartWithAnUnfinishedJob) {
  const proto::JobSpec spec = test::SyntheticJob(300, 23);
  const test::ReferenceRun reference = test::RunInProcess(SyntheticEngineFactory(), spec, 5);
  const std::string dir = test::TempDir("master");
  std::uint64_t job = 0;
  {
    test::MasterThread master(test::FastMasterOptions(dir));
    test::WorkerThread first(PlatformWorker(master.endpoint(), "glibc 2.36, maths fma, probe 1", 1));
    Client client(master.endpoint(), 2000);
    job = test::Submit(client, spec);
    while (first.evaluations_run() < 20) std::this_thread::sleep_for(1ms);
  }  // stopped mid-job
  test::MasterThread master(test::FastMasterOptions(dir));
  test::WorkerThread other(PlatformWorker(master.endpoint(), "glibc 2.36, maths sse2, probe 2", 2));
  const std::optional<absl::Status> refused = other.WaitForExit(10s);
  ASSERT_TRUE(refused.has_value()) << "after the restart a worker of another platform joined";
  EXPECT_EQ(refused->code(), absl::StatusCode::kFailedPrecondition) << *refused;
  EXPECT_EQ(other.evaluations_run(), 0);
  test::WorkerThread same(PlatformWorker(master.endpoint(), "glibc 2.36, maths fma, probe 1", 3));
  Client client(master.endpoint(), 2000);
  const proto::JobStatus s = test::WaitForJob(client, job, 30s);
  EXPECT_EQ(s.state(), proto::JOB_DONE);
  EXPECT_EQ(s.best().controller(), reference.best.controller);
}

// Submits `spec` and expects ERROR_INVALID_ARGUMENT with one line holding `message`.
void ExpectRefused(Client& client, const proto::JobSpec& spec, const std::string& message) {
  proto::Envelope req;
  *req.mutable_submit_job()->mutable_spec() = spec;
  auto reply = client.Call(req);
  ASSERT_FALSE(reply.ok()) << message;
  EXPECT_EQ(reply.status().code(), absl::StatusCode::kInvalidArgument) << reply.status();
  const std::string got(reply.status().message());
  EXPECT_NE(got.find(message), std::string::npos) << got;
  EXPECT_EQ(got.find('\n'), std::string::npos) << got;
}

// Refused at submit, whatever the engine factory: what the simulator would refuse (settings,
// scenario names) and what contradicts the job (engine.method). common/job ValidateJobSpec.
TEST(MasterTest, SubmitRefusesWhatTheSimulatorWouldRefuse) {
  test::MasterThread master(test::FastMasterOptions(test::TempDir("refuse")));
  Client client(master.endpoint(), 2000);
  proto::JobSpec spec = test::SyntheticJob(100, 1);
  spec.mutable_simulation()->set_physics_substeps(1000);
  ExpectRefused(client, spec, "simulation.physics_substeps must be in [1, 100], got 1000");
  spec = test::SyntheticJob(100, 1);
  spec.mutable_engine()->add_instances("nope-c7");
  ExpectRefused(client, spec, "engine.instances[0]: ");
  spec = test::SyntheticJob(100, 1);
  spec.mutable_engine()->set_method(proto::METHOD_PISTACCHIO);
  ExpectRefused(client, spec, "engine.method: METHOD_PISTACCHIO contradicts method METHOD_EVOCMY");
  // position_iterations: 0 runs in the simulator, so it is accepted (it was refused).
  spec = test::SyntheticJob(100, 1);
  spec.mutable_simulation()->set_position_iterations(0);
  EXPECT_NE(test::Submit(client, spec), 0u);
}

// With the design engines, their own checks refuse at submit too (engine::CreateEngineForJob).
TEST(MasterTest, SubmitRefusesWhatTheEngineWouldRefuse) {
  MasterOptions options = test::FastMasterOptions(test::TempDir("refuse-engine"));
  options.engines = DefaultEngineFactory();
  test::MasterThread master(options);
  Client client(master.endpoint(), 2000);
  proto::JobSpec spec = test::SyntheticJob(1000, 1);
  spec.mutable_engine()->mutable_evolution()->set_population(20);
  spec.mutable_engine()->mutable_evolution()->set_elites(20);
  const absl::Status expected = engine::ValidateJob(spec);
  ASSERT_FALSE(expected.ok());
  EXPECT_EQ(expected.message().rfind("engine: ", 0), 0u) << expected;
  ExpectRefused(client, spec, std::string(expected.message()));
  spec = test::SyntheticJob(999, 1);  // less than one generation of 100 x 10
  ExpectRefused(client, spec, "engine: ");
  EXPECT_NE(test::Submit(client, test::SyntheticJob(1000, 1)), 0u);
}

// A job's evaluations come over the connection page by page, in evaluation order, equal to
// the CSV the master writes on its own machine.
TEST(MasterTest, EvaluationsArePagedOverTheConnection) {
  const std::string dir = test::TempDir("master-pages");
  test::MasterThread master(test::FastMasterOptions(dir));
  test::WorkerThread worker(test::FastWorkerOptions(master.endpoint(), 2, 5));
  Client client(master.endpoint(), 2000);
  const std::uint64_t job = test::Submit(client, test::SyntheticJob(120, 3));
  ASSERT_EQ(test::WaitForJob(client, job, 30s).state(), proto::JOB_DONE);

  auto page = [&](std::uint64_t from, std::uint32_t limit) {
    proto::Envelope req;
    req.mutable_get_job_evaluations()->set_job_id(job);
    req.mutable_get_job_evaluations()->set_from_evaluation(from);
    req.mutable_get_job_evaluations()->set_limit(limit);
    auto reply = client.Call(req);
    EXPECT_TRUE(reply.ok()) << reply.status();
    return reply.ok() ? reply->job_evaluations() : proto::JobEvaluations();
  };
  const proto::JobEvaluations first = page(0, 50);
  ASSERT_EQ(first.rows_size(), 50);
  EXPECT_TRUE(first.more());
  const proto::JobEvaluations second = page(first.rows(49).evaluation_id() + 1, 50);
  ASSERT_EQ(second.rows_size(), 50);
  EXPECT_TRUE(second.more());
  EXPECT_GT(second.rows(0).evaluation_id(), first.rows(49).evaluation_id());
  const proto::JobEvaluations last = page(second.rows(49).evaluation_id() + 1, 50);
  EXPECT_EQ(last.rows_size(), 20);
  EXPECT_FALSE(last.more());
  const proto::JobEvaluations all = page(0, 0);  // the master's page size: one page here
  EXPECT_EQ(all.rows_size(), 120);
  EXPECT_FALSE(all.more());

  auto fetched = client.Evaluations(job, 7);  // 18 pages
  ASSERT_TRUE(fetched.ok()) << fetched.status();
  ASSERT_EQ(fetched->size(), 120u);
  proto::Envelope get;
  get.mutable_get_job_result()->set_job_id(job);
  auto result = client.Call(get);
  ASSERT_TRUE(result.ok()) << result.status();
  std::ifstream in(result->job_result().evaluations_csv());
  const std::string on_master((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(shepherd::client::EvaluationsCsv(job, *fetched), on_master);

  auto unknown = client.Evaluations(job + 100);
  EXPECT_TRUE(absl::IsNotFound(unknown.status())) << unknown.status();
}

// The job list comes in pages of at most `limit` jobs, in id order, without specs.
TEST(MasterTest, JobsAreListedInPages) {
  MasterOptions options = test::FastMasterOptions(test::TempDir("master-jobs"));
  options.max_open_jobs_per_client = 0;  // no limit: 25 open jobs of one client
  test::MasterThread master(options);
  Client client(master.endpoint(), 2000);  // no worker: the jobs stay open
  for (int i = 0; i < 25; ++i) ASSERT_NE(test::Submit(client, test::SyntheticJob(50, i)), 0u);
  auto page = [&](std::uint64_t from, std::uint32_t limit) {
    proto::Envelope req;
    req.mutable_list_jobs()->set_from_job_id(from);
    req.mutable_list_jobs()->set_limit(limit);
    auto reply = client.Call(req);
    EXPECT_TRUE(reply.ok()) << reply.status();
    return reply.ok() ? reply->list_jobs_reply() : proto::ListJobsReply();
  };
  const proto::ListJobsReply first = page(0, 10);
  ASSERT_EQ(first.jobs_size(), 10);
  EXPECT_TRUE(first.more());
  EXPECT_EQ(first.jobs(0).job_id(), 1u);
  EXPECT_FALSE(first.jobs(0).has_spec());
  const proto::ListJobsReply rest = page(first.jobs(9).job_id() + 1, 100);
  ASSERT_EQ(rest.jobs_size(), 15);
  EXPECT_FALSE(rest.more());
  EXPECT_EQ(rest.jobs(0).job_id(), 11u);
  EXPECT_EQ(page(26, 10).jobs_size(), 0);
  EXPECT_EQ(page(0, 0).jobs_size(), 25);  // the master's page: 1 000 jobs

  auto all = client.Jobs(0, 4);  // 7 pages
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->jobs_size(), 25);
  for (int i = 0; i < 25; ++i) EXPECT_EQ(all->jobs(i).job_id(), static_cast<std::uint64_t>(i + 1));
  EXPECT_FALSE(all->more());
}

TEST(MasterTest, WorkerLeavingMidJobChangesNothing) {
  const proto::JobSpec spec = test::SyntheticJob(240, 3);
  const test::ReferenceRun reference = test::RunInProcess(SyntheticEngineFactory(), spec, 1);
  const std::string dir = test::TempDir("master");
  std::uint64_t job = 0;
  {
    test::MasterThread master(test::FastMasterOptions(dir));
    auto quitter = std::make_unique<test::WorkerThread>(
        test::FastWorkerOptions(master.endpoint(), 2, 5));
    Client client(master.endpoint(), 2000);
    job = test::Submit(client, spec);
    while (quitter->evaluations_run() < 30) std::this_thread::sleep_for(1ms);
    quitter.reset();  // leaves with evaluations in flight
    test::WorkerThread late(test::FastWorkerOptions(master.endpoint(), 2, 6));
    proto::JobStatus s = test::WaitForJob(client, job, 30s);
    EXPECT_EQ(s.state(), proto::JOB_DONE);
    EXPECT_EQ(s.best().controller(), reference.best.controller);
    EXPECT_GT(late.evaluations_run(), 0);
  }
  EXPECT_EQ(StoredEvaluations(dir, job), reference.evaluations);
}

TEST(MasterTest, TwoJobsShareTheWorkers) {
  const std::string dir = test::TempDir("master");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 2000);
  // Submitted before any worker, so that neither has a head start.
  std::uint64_t a = test::Submit(client, test::SyntheticJob(600, 1));
  std::uint64_t b = test::Submit(client, test::SyntheticJob(600, 2));
  test::WorkerThread w1(test::FastWorkerOptions(master.endpoint(), 2, 1));
  test::WorkerThread w2(test::FastWorkerOptions(master.endpoint(), 2, 2));
  proto::JobStatus sa, sb;
  for (;;) {
    proto::Envelope req;
    req.mutable_list_jobs();
    auto reply = client.Call(req);
    ASSERT_TRUE(reply.ok());
    ASSERT_EQ(reply->list_jobs_reply().jobs_size(), 2);
    sa = reply->list_jobs_reply().jobs(0);
    sb = reply->list_jobs_reply().jobs(1);
    if (sa.state() == proto::JOB_DONE || sb.state() == proto::JOB_DONE) break;
    std::this_thread::sleep_for(5ms);
  }
  // When the first is done, the other has had a fair share (it cannot be far behind).
  EXPECT_GE(std::min(sa.results(), sb.results()), 400) << sa.results() << " vs " << sb.results();
  test::WaitForJob(client, a, 30s);
  test::WaitForJob(client, b, 30s);
}

TEST(MasterTest, CancelStopsAJob) {
  const std::string dir = test::TempDir("master");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 2000);
  std::uint64_t job = test::Submit(client, test::SyntheticJob(100000, 1));
  test::WorkerThread w(test::FastWorkerOptions(master.endpoint(), 2, 1));
  proto::Envelope req;
  req.mutable_cancel_job()->set_job_id(job);
  auto reply = client.Call(req);
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->job_status().state(), proto::JOB_CANCELLED);
  std::this_thread::sleep_for(100ms);
  proto::JobStatus s = test::WaitForJob(client, job, 1s);
  EXPECT_EQ(s.state(), proto::JOB_CANCELLED);
  EXPECT_LT(s.results(), 100000);
  proto::Envelope missing;
  missing.mutable_get_job_status()->set_job_id(424242);
  EXPECT_TRUE(absl::IsNotFound(client.Call(missing).status()));
  proto::Envelope bad;
  bad.mutable_submit_job()->mutable_spec()->set_method(proto::METHOD_EVOCMY);
  auto refused = client.Call(bad);
  EXPECT_TRUE(absl::IsInvalidArgument(refused.status())) << refused.status();
}

// Sends raw frames to the master and returns the Error it answers with.
class RawPeer {
 public:
  explicit RawPeer(const std::string& endpoint) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.connect(endpoint);
  }
  proto::ErrorCode Exchange(const std::vector<std::string>& frames) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      socket_.send(zmq::buffer(frames[i]),
                   i + 1 < frames.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
    }
    zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 1, std::chrono::milliseconds(3000));
    if (!(items[0].revents & ZMQ_POLLIN)) return proto::ERROR_UNSPECIFIED;
    zmq::message_t reply;
    (void)socket_.recv(reply);
    proto::Envelope e;
    EXPECT_TRUE(e.ParseFromArray(reply.data(), static_cast<int>(reply.size())));
    EXPECT_TRUE(e.has_error());
    return e.error().code();
  }

 private:
  zmq::context_t context_{1};
  zmq::socket_t socket_{context_, zmq::socket_type::dealer};
};

TEST(MasterTest, HostileFramesAreAnsweredAndTheJobIsUnaffected) {
  const proto::JobSpec spec = test::SyntheticJob(240, 21);
  const test::ReferenceRun reference = test::RunInProcess(SyntheticEngineFactory(), spec, 1);
  const std::string dir = test::TempDir("master");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 2000);
  std::uint64_t job = test::Submit(client, spec);
  test::WorkerThread w(test::FastWorkerOptions(master.endpoint(), 2, 1));
  RawPeer peer(master.endpoint());

  EXPECT_EQ(peer.Exchange({"\xff\xfe garbage \x01"}), proto::ERROR_MALFORMED);
  std::string valid = wire::Encode([] {
    proto::Envelope e = wire::NewEnvelope(5);
    e.mutable_list_jobs();
    return e;
  }());
  proto::Envelope full = wire::NewEnvelope(1);
  full.mutable_hello()->set_worker_id(std::string(300, 'w'));
  std::string truncated = wire::Encode(full).substr(0, 40);
  EXPECT_EQ(peer.Exchange({truncated}), proto::ERROR_MALFORMED);
  EXPECT_EQ(peer.Exchange({std::string()}), proto::ERROR_MALFORMED);
  EXPECT_EQ(peer.Exchange({std::string(wire::kMaxMessageBytes + 1, 'x')}), proto::ERROR_TOO_LARGE);
  proto::Envelope old = wire::NewEnvelope(1);
  old.set_version(99);
  old.mutable_list_jobs();
  EXPECT_EQ(peer.Exchange({wire::Encode(old)}), proto::ERROR_VERSION);
  EXPECT_EQ(peer.Exchange({valid, valid}), proto::ERROR_MALFORMED);
  proto::Envelope wrong_way = wire::NewEnvelope(1);
  wrong_way.mutable_evaluation_batch()->set_job_id(job);
  EXPECT_EQ(peer.Exchange({wire::Encode(wrong_way)}), proto::ERROR_MALFORMED);
  // Results from a stranger are refused, not journaled.
  proto::Envelope forged = wire::NewEnvelope(1);
  proto::EvaluationResult* r = forged.mutable_result_batch()->add_results();
  r->set_job_id(job);
  r->set_evaluation_id(1);
  r->set_cost(-1e9);
  EXPECT_EQ(peer.Exchange({wire::Encode(forged)}), proto::ERROR_UNKNOWN_WORKER);
  proto::Envelope bad_hello = wire::NewEnvelope(1);
  bad_hello.mutable_hello()->set_threads(-3);
  EXPECT_EQ(peer.Exchange({wire::Encode(bad_hello)}), proto::ERROR_INVALID_ARGUMENT);

  proto::JobStatus s = test::WaitForJob(client, job, 30s);
  EXPECT_EQ(s.state(), proto::JOB_DONE);
  EXPECT_EQ(s.best().controller(), reference.best.controller);
  master.Stop();
  EXPECT_TRUE(master.status().ok()) << master.status();
  EXPECT_EQ(StoredEvaluations(dir, job), reference.evaluations);
}

TEST(MasterTest, RestartResumesFromTheJournal) {
  const proto::JobSpec spec = test::SyntheticJob(480, 8);
  const test::ReferenceRun reference = test::RunInProcess(SyntheticEngineFactory(), spec, 1);
  const std::string dir = test::TempDir("master");
  std::uint64_t job = 0;
  std::int64_t journaled = 0;
  {
    test::MasterThread master(test::FastMasterOptions(dir));
    Client client(master.endpoint(), 2000);
    job = test::Submit(client, spec);
    test::WorkerThread w(test::FastWorkerOptions(master.endpoint(), 2, 1));
    while (w.evaluations_run() < 100) std::this_thread::sleep_for(1ms);
  }  // stopped (as by SIGTERM) mid-job
  journaled = static_cast<std::int64_t>(StoredEvaluations(dir, job).size());
  ASSERT_GT(journaled, 0);
  ASSERT_LT(journaled, 480);
  {
    test::MasterThread master(test::FastMasterOptions(dir));
    Client client(master.endpoint(), 2000);
    test::WorkerThread w(test::FastWorkerOptions(master.endpoint(), 2, 2));
    proto::JobStatus s = test::WaitForJob(client, job, 30s);
    EXPECT_EQ(s.state(), proto::JOB_DONE);
    EXPECT_EQ(s.best().controller(), reference.best.controller);
    // Only what was not journaled ran again.
    EXPECT_EQ(s.dispatched(), 480 - journaled);
  }
  EXPECT_EQ(StoredEvaluations(dir, job), reference.evaluations);
}

}  // namespace
}  // namespace shepherd::service
