#include "shepherd/dashboard/snapshot_json.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace shepherd::dashboard {
namespace {

std::string Number(double x) {
  if (!std::isfinite(x)) return "null";
  return absl::StrFormat("%.10g", x);
}

std::string JobJson(const JobView& job) {
  const proto::JobStatus& s = job.status;
  std::vector<std::string> curve;
  curve.reserve(job.curve.size());
  for (const CurvePoint& p : job.curve) curve.push_back(absl::StrCat("[", p.results, ",", Number(p.best_cost), "]"));
  return absl::StrCat(
      "{\"id\":", s.job_id(), ",\"name\":", JsonString(s.name()),
      ",\"state\":", JsonString(proto::JobState_Name(s.state())),
      ",\"method\":", JsonString(proto::Method_Name(s.spec().method())),
      ",\"scenario\":", JsonString(s.spec().scenario()), ",\"budget\":", s.budget(),
      ",\"budget_used\":", s.budget_used(), ",\"results\":", s.results(),
      ",\"in_flight\":", s.in_flight(), ",\"iteration\":", s.iteration(),
      ",\"evaluations_per_second\":", Number(s.evaluations_per_second()),
      ",\"best_cost\":", s.has_best() ? Number(s.best().estimated_cost()) : "null",
      ",\"best_evaluations\":", s.has_best() ? s.best().evaluations() : 0,
      ",\"best_controller\":", JsonString(s.has_best() ? s.best().controller() : ""),
      ",\"error\":", JsonString(s.error()), ",\"owner\":", JsonString(s.owner()),
      ",\"curve\":[", absl::StrJoin(curve, ","), "]}");
}

std::string WorkerJson(const WorkerView& w) {
  return absl::StrCat("{\"id\":", JsonString(w.info.worker_id()),
                      ",\"hostname\":", JsonString(w.info.hostname()),
                      ",\"threads\":", w.info.threads(), ",\"in_flight\":", w.info.in_flight(),
                      ",\"completed\":", w.info.completed(),
                      ",\"last_seen_ms_ago\":", w.info.last_seen_ms_ago(),
                      ",\"evaluations_per_second\":", Number(w.evaluations_per_second), "}");
}

}  // namespace

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '<': out += "\\u003c"; break;  // safe inside HTML too
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += absl::StrFormat("\\u%04x", static_cast<unsigned char>(c));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string SnapshotJson(const Snapshot& snapshot) {
  std::vector<std::string> jobs, workers;
  for (const JobView& j : snapshot.jobs) jobs.push_back(JobJson(j));
  for (const WorkerView& w : snapshot.workers) workers.push_back(WorkerJson(w));
  return absl::StrCat("{\"version\":", snapshot.version, ",\"master\":", JsonString(snapshot.master),
                      ",\"error\":", JsonString(snapshot.error), ",\"jobs\":[",
                      absl::StrJoin(jobs, ","), "],\"workers\":[", absl::StrJoin(workers, ","),
                      "]}");
}

}  // namespace shepherd::dashboard
