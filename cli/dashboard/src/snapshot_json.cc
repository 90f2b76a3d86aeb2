#include "shepherd/dashboard/snapshot_json.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "shepherd/json/json.h"

namespace shepherd::dashboard {
namespace {

using json::Number;
using json::String;

std::string JobJson(const JobView& job) {
  const proto::JobStatus& s = job.status;
  std::vector<std::string> curve;
  curve.reserve(job.curve.size());
  for (const CurvePoint& p : job.curve) curve.push_back(absl::StrCat("[", Number(p.results), ",", Number(p.best_cost), "]"));
  return absl::StrCat(
      "{\"id\":", Number(s.job_id()), ",\"name\":", String(s.name()),
      ",\"state\":", String(proto::JobState_Name(s.state())),
      ",\"method\":", String(proto::Method_Name(s.spec().method())),
      ",\"scenario\":", String(s.spec().scenario()), ",\"budget\":", Number(s.budget()),
      ",\"budget_used\":", Number(s.budget_used()), ",\"results\":", Number(s.results()),
      ",\"in_flight\":", Number(s.in_flight()), ",\"iteration\":", Number(s.iteration()),
      ",\"evaluations_per_second\":", Number(s.evaluations_per_second()),
      ",\"best_cost\":", s.has_best() ? Number(s.best().estimated_cost()) : "null",
      ",\"best_evaluations\":", Number(s.has_best() ? s.best().evaluations() : 0),
      ",\"best_controller\":", String(s.has_best() ? s.best().controller() : ""),
      ",\"error\":", String(s.error()), ",\"owner\":", String(s.owner()),
      ",\"curve\":[", absl::StrJoin(curve, ","), "]}");
}

std::string WorkerJson(const WorkerView& w) {
  return absl::StrCat("{\"id\":", String(w.info.worker_id()),
                      ",\"hostname\":", String(w.info.hostname()),
                      ",\"threads\":", Number(w.info.threads()), ",\"in_flight\":", Number(w.info.in_flight()),
                      ",\"completed\":", Number(w.info.completed()),
                      ",\"last_seen_ms_ago\":", Number(w.info.last_seen_ms_ago()),
                      ",\"evaluations_per_second\":", Number(w.evaluations_per_second), "}");
}

}  // namespace

std::string SnapshotJson(const Snapshot& snapshot) {
  std::vector<std::string> jobs, workers;
  for (const JobView& j : snapshot.jobs) jobs.push_back(JobJson(j));
  for (const WorkerView& w : snapshot.workers) workers.push_back(WorkerJson(w));
  return absl::StrCat("{\"version\":", Number(snapshot.version), ",\"master\":", String(snapshot.master),
                      ",\"error\":", String(snapshot.error), ",\"jobs\":[",
                      absl::StrJoin(jobs, ","), "],\"workers\":[", absl::StrJoin(workers, ","),
                      "]}");
}

}  // namespace shepherd::dashboard
