// The dashboard's board and its JSON (what the page is sent), and Graphviz in-process.
#include "gtest/gtest.h"
#include "shepherd/dashboard/board.h"
#include "shepherd/dashboard/snapshot_json.h"
#include "shepherd/graphviz/render.h"
#include "shepherd/json/json.h"

namespace shepherd::dashboard {
namespace {

proto::JobStatus Job(std::uint64_t id, std::int64_t results, double best) {
  proto::JobStatus s;
  s.set_job_id(id);
  s.set_state(proto::JOB_RUNNING);
  s.set_budget(1000);
  s.set_results(results);
  if (best >= 0) s.mutable_best()->set_estimated_cost(best);
  return s;
}

TEST(BoardTest, JobsInIdOrderWithTheirSpecAndCurve) {
  Board board("tcp://m:1");
  proto::JobStatus full = Job(7, 0, -1);
  full.mutable_spec()->set_scenario("herding-c2");
  board.UpdateJob(full);
  board.UpdateJob(Job(3, 5, 2.0));
  board.UpdateJob(Job(7, 10, 4.0));  // an event: no spec
  board.UpdateJob(Job(7, 20, 3.5));
  board.UpdateJob(Job(7, 15, 3.0));  // an older listing: ignored
  const Snapshot s = board.Get();
  ASSERT_EQ(s.jobs.size(), 2u);
  EXPECT_EQ(s.jobs[0].status.job_id(), 3u);
  EXPECT_EQ(s.jobs[1].status.spec().scenario(), "herding-c2");
  EXPECT_EQ(s.jobs[1].status.results(), 20);
  ASSERT_EQ(s.jobs[1].curve.size(), 2u);
  EXPECT_EQ(s.jobs[1].curve[1].results, 20);
  EXPECT_EQ(s.jobs[1].curve[1].best_cost, 3.5);
}

TEST(BoardTest, TheCurveStaysShortAndKeepsTheLatestPoint) {
  Board board("m");
  for (int i = 1; i <= 5000; ++i) board.UpdateJob(Job(1, i, 1000.0 - i * 0.1));
  const Snapshot s = board.Get();
  EXPECT_LE(s.jobs[0].curve.size(), Board::kMaxCurvePoints);
  EXPECT_GT(s.jobs[0].curve.size(), Board::kMaxCurvePoints / 4);
  EXPECT_EQ(s.jobs[0].curve.back().results, 5000);
  EXPECT_EQ(s.jobs[0].curve.front().results, 1);
}

TEST(BoardTest, WorkerThroughputFromTwoPolls) {
  Board board("m");
  proto::WorkerInfo w;
  w.set_worker_id("a");
  w.set_completed(100);
  const auto t0 = std::chrono::steady_clock::now();
  board.SetWorkers({w}, t0);
  EXPECT_EQ(board.Get().workers[0].evaluations_per_second, 0);
  w.set_completed(150);
  board.SetWorkers({w}, t0 + std::chrono::seconds(2));
  EXPECT_DOUBLE_EQ(board.Get().workers[0].evaluations_per_second, 25.0);
}

TEST(BoardTest, WaitForChangeSeesAnUpdate) {
  Board board("m");
  const std::uint64_t v = board.Get().version;
  EXPECT_EQ(board.WaitForChange(v, std::chrono::milliseconds(1)), v);
  board.SetError("gone");
  EXPECT_NE(board.WaitForChange(v, std::chrono::milliseconds(1)), v);
}

// The one JSON convention of every --json (shepherd/json/json.h): 64-bit numbers exactly,
// doubles shortest round-trip, strings escaped as json::String does; a queued job says so.
TEST(SnapshotJsonTest, TheOneJsonConventionAndTheQueuedState) {
  Board board("tcp://m:1");
  proto::JobStatus s = Job(2, 40, -1);
  s.set_name("a \"b\"\n<c>");
  s.set_evaluations_per_second(0.1 + 0.2);
  s.set_budget(std::int64_t{1} << 40);
  board.UpdateJob(s);
  proto::JobStatus queued = Job(3, 0, -1);
  queued.set_state(proto::JOB_QUEUED);
  board.UpdateJob(queued);
  const std::string json = SnapshotJson(board.Get());
  EXPECT_EQ(json.find("{\"version\":2,\"master\":\"tcp://m:1\",\"error\":\"\",\"jobs\":[{\"id\":2,"), 0u) << json;
  EXPECT_NE(json.find("\"budget\":1099511627776,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"evaluations_per_second\":0.30000000000000004,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"best_cost\":null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\":" + json::String(s.name()) + ","), std::string::npos) << json;
  EXPECT_NE(json.find("\"state\":\"JOB_RUNNING\""), std::string::npos) << json;
  EXPECT_NE(json.find("{\"id\":3,\"name\":\"\",\"state\":\"JOB_QUEUED\","), std::string::npos) << json;
}

TEST(GraphvizTest, DrawsAGraphAndRefusesText) {
  auto svg = graphviz::DotToSvg("digraph g { a -> b; b -> c; }");
  ASSERT_TRUE(svg.ok()) << svg.status();
  EXPECT_NE(svg->find("<svg"), std::string::npos);
  EXPECT_NE(svg->find("<title>a&#45;&gt;b</title>"), std::string::npos) << *svg;
  EXPECT_FALSE(graphviz::DotToSvg("this is { not a graph").ok());
}

}  // namespace
}  // namespace shepherd::dashboard
