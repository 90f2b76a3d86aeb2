#include "shepherd/experiment/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <limits>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/experiment/master_client.h"
#include "shepherd/report/results.h"
#include "shepherd/local/local_runner.h"

namespace shepherd::experiment {
namespace {

namespace fs = std::filesystem;
// method, scenario, budget (0 in the classic layout and for manual and rwalk), run
using Key = std::tuple<std::string, std::string, std::int64_t, int>;

absl::Status ReadWholeFile(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  out = buffer.str();
  return absl::OkStatus();
}

absl::Status WriteWholeFile(const fs::path& path, std::string_view text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) return absl::InternalError(absl::StrCat("cannot write ", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return absl::InternalError(absl::StrCat("cannot rename ", tmp.string(), ": ", ec.message()));
  return absl::OkStatus();
}

// Cuts an interrupted last line and writes the header of a new or empty table.
absl::Status PrepareTable(const fs::path& path, std::string_view header) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    std::string text;
    absl::Status s = ReadWholeFile(path, text);
    if (!s.ok()) return s;
    const size_t last = text.rfind('\n');
    const size_t keep = last == std::string::npos ? 0 : last + 1;
    if (keep != text.size()) {
      fs::resize_file(path, keep, ec);
      if (ec) return absl::InternalError(absl::StrCat("cannot truncate ", path.string()));
    }
    if (keep > 0) return absl::OkStatus();
  }
  return WriteWholeFile(path, std::string(header) + "\n");
}

// Appends lines and flushes them to the file before returning.
absl::Status AppendLines(const fs::path& path, const std::string& lines) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << lines;
  out.flush();
  out.close();
  if (!out) return absl::InternalError(absl::StrCat("cannot append to ", path.string()));
  return absl::OkStatus();
}

std::string FormatSeconds(double s) {
  if (s < 60) return absl::StrFormat("%.0f s", s);
  if (s < 3600) return absl::StrFormat("%.1f min", s / 60);
  return absl::StrFormat("%.1f h", s / 3600);
}

class Runner {
 public:
  Runner(const Experiment& e, fs::path dir, const RunOptions& options)
      : e_(e), dir_(std::move(dir)), options_(options) {}
  ~Runner() {
    abandon_.store(true);
    for (auto& [position, run] : launched_) run.wait();  // their jobs cancelled
  }

  absl::StatusOr<RunSummary> Run();

 private:
  bool Sweep() const { return layout_ == TableLayout::kSweep; }
  Key KeyOf(const PlannedRun& p) const {
    return {std::string(MethodName(p.method)), p.scenario.name,
            Sweep() ? p.budget : 0, p.run};
  }
  Key KeyOf(const DesignRow& d) const {
    return {d.method, d.scenario, Sweep() ? d.budget : 0, d.run};
  }
  Key KeyOf(const EvaluationRow& r) const { return {r.method, r.scenario, r.budget, r.run}; }
  Key KeyOf(const AssessmentRow& r) const { return {r.method, r.scenario, r.budget, r.run}; }
  absl::Status PrepareFolder(const ResultsTables& tables);
  bool StopRequested() const {
    return options_.stop != nullptr && options_.stop->load(std::memory_order_relaxed);
  }
  void Say(const std::string& line) {
    if (options_.progress) *options_.progress << line << std::endl;
  }
  // Designs one automatic run (plan[position]); fills the rows. Cancelled if a stop was
  // requested. On a master: waits for the job LaunchAhead started.
  absl::Status Design(const PlannedRun& run, size_t position, DesignRow& design,
                      std::vector<EvaluationRow>& rows);
  // On a master: starts the automatic runs from plan[from] on, not designed yet, until
  // jobs_at_once are under way (each waits for its job on its own thread and connection).
  // The results are written in plan order by Run, so the folder is the same either way.
  void LaunchAhead(const std::vector<PlannedRun>& plan, size_t from, const std::set<Key>& designed);
  absl::Status DesignLocally(const PlannedRun& run, DesignRow& design,
                             std::vector<EvaluationRow>& rows);
  // The assessments of `run` whose index is not in `done` (1-based), in index order.
  absl::StatusOr<std::vector<AssessmentRow>> Assess(const PlannedRun& run,
                                                    const std::string& controller,
                                                    const std::set<int>& done);
  absl::Status WriteDesignFile(const PlannedRun& run, const std::string& controller,
                               DesignRow& design);

  const Experiment& e_;
  const TableLayout layout_ = e_.sweep_layout ? TableLayout::kSweep : TableLayout::kClassic;
  fs::path dir_;
  const RunOptions& options_;
  RunSummary summary_;
  struct RemoteRun {
    absl::Status status;
    MasterDesign design;
  };
  std::map<size_t, std::future<RemoteRun>> launched_;  // by position in the plan
  // Set when Run returns: jobs launched ahead and not needed any more are cancelled (unless
  // keep_jobs).
  std::atomic<bool> abandon_{false};
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

absl::Status Runner::PrepareFolder(const ResultsTables& tables) {
  std::error_code ec;
  fs::create_directories(dir_ / "designs", ec);
  if (ec) return absl::InternalError(absl::StrCat("cannot create ", (dir_ / "designs").string(), ": ", ec.message()));
  const fs::path spec_path = dir_ / "experiment.txtpb";
  const std::string canonical = CanonicalText(e_);
  if (fs::exists(spec_path, ec)) {
    std::string existing;
    absl::Status s = ReadWholeFile(spec_path, existing);
    if (!s.ok()) return s;
    if (existing != canonical) {
      // A sweep may grow by budgets (run the new budgets' design runs, keep the rest).
      auto before = ParseExperiment(existing, spec_path.string());
      if (!before.ok() || !ExtendsSweep(e_, *before)) {
        return absl::FailedPreconditionError(absl::StrCat(
            spec_path.string(), " holds a different experiment: use another results folder, or "
                                "the same experiment file (or the same sweep with budgets added) to resume"));
      }
      absl::Status s = WriteWholeFile(spec_path, canonical);
      if (!s.ok()) return s;
    }
  } else {
    absl::Status s = WriteWholeFile(spec_path, canonical);
    if (!s.ok()) return s;
  }
  for (auto [name, header] : {std::pair{"evaluations.csv", EvaluationsHeader(layout_)},
                              std::pair{"designs.csv", kDesignsHeader},
                              std::pair{"assessment.csv", AssessmentHeader(layout_)}}) {
    absl::Status s = PrepareTable(dir_ / name, header);
    if (!s.ok()) return s;
  }
  // Evaluations of runs that never finished are dropped: the run starts over.
  std::set<Key> finished;
  for (const DesignRow& d : tables.designs) finished.insert(KeyOf(d));
  bool stale = false;
  for (const EvaluationRow& r : tables.evaluations) {
    if (!finished.count(KeyOf(r))) stale = true;
  }
  if (stale) {
    std::string text = std::string(EvaluationsHeader(layout_)) + "\n";
    for (const EvaluationRow& r : tables.evaluations) {
      if (finished.count(KeyOf(r))) absl::StrAppend(&text, FormatRow(r, layout_), "\n");
    }
    absl::Status s = WriteWholeFile(dir_ / "evaluations.csv", text);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::Status Runner::WriteDesignFile(const PlannedRun& run, const std::string& controller,
                                     DesignRow& design) {
  const bool genome = controller.rfind("evocmy", 0) == 0;
  design.design_file = absl::StrCat("designs/", RunKey(e_, run), genome ? ".genome" : ".fsm");
  std::string text = absl::StrCat("# ", MethodLabel(run.method), " design for ",
                                  run.scenario.name, ", run ", run.run);
  if (IsAutomatic(run.method)) {
    absl::StrAppend(&text, ", design-run seed ", run.run_seed, ", budget ", run.budget);
  }
  absl::StrAppend(&text, "\n", controller, "\n");
  design.design = genome ? design.design_file : controller;
  return WriteWholeFile(dir_ / design.design_file, text);
}

absl::StatusOr<std::vector<AssessmentRow>> Runner::Assess(const PlannedRun& run,
                                                          const std::string& controller,
                                                          const std::set<int>& done) {
  std::vector<AssessmentRow> rows;
  for (int a = 1; a <= static_cast<int>(run.assessment_seeds.size()); ++a) {
    if (done.count(a)) continue;
    eval::EvaluationRequest request;
    request.controller = controller;
    if (run.scenario.world) {
      request.world = run.scenario.world;
    } else {
      request.scenario = *run.scenario.paper;
      request.settings = e_.settings;
    }
    request.seed = run.assessment_seeds[a - 1];
    auto outcome = eval::Evaluate(request);
    if (!outcome.ok()) {
      return absl::InternalError(
          absl::StrCat("assessing ", RunKey(e_, run), ": ", outcome.status().message()));
    }
    ++summary_.simulations;
    AssessmentRow row;
    row.method = std::string(MethodName(run.method));
    row.scenario = run.scenario.name;
    row.budget = Sweep() ? run.budget : 0;
    row.run = run.run;
    row.assessment = a;
    row.seed = request.seed;
    row.score = outcome->score;
    row.cost = outcome->cost;
    rows.push_back(std::move(row));
  }
  return rows;
}

absl::Status Runner::DesignLocally(const PlannedRun& run, DesignRow& design,
                                   std::vector<EvaluationRow>& rows) {
  const proto::JobSpec job = JobSpecFor(e_, run);
  auto engine = engine::CreateEngineForJob(job);
  if (!engine.ok()) return engine.status();
  std::mutex mu;
  std::map<std::uint64_t, EvaluationRow> recorded;  // by task id: the table is in task order
  const std::string method(MethodName(run.method));
  const std::string scenario = run.scenario.name;
  const local::TaskEvaluator simulate = run.scenario.world ? local::SimulatorEvaluator(run.scenario.world)
                                                           : local::SimulatorEvaluator(e_.settings);
  local::TaskEvaluator evaluator =
      [&](const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    if (StopRequested()) return absl::CancelledError("stopped");
    auto result = simulate(task);
    if (!result.ok()) return result.status();
    EvaluationRow row{method,      scenario,      run.run,       task.id,      task.candidate,
                      task.instance_index, task.seed, result->cost, result->score,
                      Sweep() ? run.budget : 0};
    std::lock_guard lock(mu);
    recorded[task.id] = std::move(row);
    return result;
  };
  auto last_line = std::chrono::steady_clock::now();
  const std::string key = RunKey(e_, run);
  local::ProgressCallback progress = [&](const engine::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_line).count() < options_.progress_interval_s) return;
    last_line = now;
    Say(absl::StrFormat("  %s: %d/%d simulations, iteration %d, best estimate %s", key,
                        p.results, p.budget, p.iteration,
                        p.best ? absl::StrFormat("%.4g", p.best->estimated_cost) : "-"));
  };
  auto best = local::RunEngine(**engine, evaluator, std::max(1, options_.threads), progress);
  if (!best.ok()) {
    if (StopRequested()) return absl::CancelledError("stopped");
    return best.status();
  }
  for (auto& [id, row] : recorded) rows.push_back(std::move(row));
  summary_.simulations += static_cast<std::int64_t>(rows.size());
  design.seed = run.run_seed;
  design.engine_seed = engine::EngineConfigForJob(job).seed();
  design.budget = run.budget;
  design.evaluations = static_cast<std::int64_t>(rows.size());
  design.estimated_cost = best->estimated_cost;
  return WriteDesignFile(run, best->controller, design);
}

void Runner::LaunchAhead(const std::vector<PlannedRun>& plan, size_t from,
                         const std::set<Key>& designed) {
  if (options_.master.empty()) return;
  const size_t at_once = static_cast<size_t>(std::max(1, options_.jobs_at_once));
  for (size_t i = from; i < plan.size() && launched_.size() < at_once; ++i) {
    const PlannedRun& run = plan[i];
    if (!IsAutomatic(run.method) || designed.count(KeyOf(run)) || launched_.count(i)) continue;
    // One connection a job; only the first in plan order prints its progress.
    launched_[i] = std::async(std::launch::async, [this, run, first = launched_.empty()] {
      RemoteRun r;
      r.status = DesignOnMaster(options_.master, options_.master_timeout_ms,
                                options_.master_curve_key, options_.curve_key, e_, run,
                                options_.stop, first ? options_.progress : nullptr, r.design,
                                &abandon_, options_.keep_jobs);
      return r;
    });
  }
}

absl::Status Runner::Design(const PlannedRun& run, size_t position, DesignRow& design,
                            std::vector<EvaluationRow>& rows) {
  if (options_.master.empty()) return DesignLocally(run, design, rows);
  auto launched = launched_.find(position);
  if (launched == launched_.end()) return absl::InternalError("design run not launched");
  RemoteRun remote = launched->second.get();
  launched_.erase(launched);
  if (!remote.status.ok()) return remote.status;
  rows = std::move(remote.design.evaluations);
  for (EvaluationRow& r : rows) r.budget = Sweep() ? run.budget : 0;
  summary_.simulations += static_cast<std::int64_t>(rows.size());
  design.seed = run.run_seed;
  design.engine_seed = EngineSeed(run.run_seed);
  design.budget = run.budget;
  design.evaluations = static_cast<std::int64_t>(rows.size());
  design.estimated_cost = remote.design.estimated_cost;
  return WriteDesignFile(run, remote.design.controller, design);
}

absl::StatusOr<RunSummary> Runner::Run() {
  // Every engine must accept its budget (F-race has a minimum): refused now, before any work,
  // rather than midway through a sweep. One check per method and budget (the scenario does
  // not change what an engine accepts).
  const std::vector<PlannedRun> plan = Plan(e_);
  std::set<std::pair<Method, std::int64_t>> checked;
  for (const PlannedRun& run : plan) {
    if (!IsAutomatic(run.method) || !checked.insert({run.method, run.budget}).second) continue;
    auto engine = engine::CreateEngineForJob(JobSpecFor(e_, run));
    if (!engine.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(MethodName(run.method), " at budget ", run.budget,
                                                     ": ", engine.status().message()));
    }
  }
  auto tables = ReadResults(dir_.string());
  if (!tables.ok()) return tables.status();
  absl::Status prepared = PrepareFolder(*tables);
  if (!prepared.ok()) return prepared;

  std::map<Key, DesignRow> designs;
  for (const DesignRow& d : tables->designs) designs[KeyOf(d)] = d;
  std::map<Key, std::set<int>> assessments_done;  // the assessment indices found per run
  for (const AssessmentRow& a : tables->assessments) assessments_done[KeyOf(a)].insert(a.assessment);
  std::set<Key> assessed;  // runs with all their assessments
  for (const auto& [key, indices] : assessments_done) {
    if (static_cast<int>(indices.size()) >= e_.assessments) assessed.insert(key);
  }

  summary_.planned = static_cast<int>(plan.size());
  for (const PlannedRun& run : plan) {
    if (assessed.count(KeyOf(run)) && designs.count(KeyOf(run))) ++summary_.already_done;
  }
  Say(absl::StrFormat("experiment %s: %d runs planned, %d already done, %s", e_.spec.name(),
                      summary_.planned, summary_.already_done,
                      options_.master.empty()
                          ? absl::StrFormat("%d local threads", std::max(1, options_.threads))
                          : "master " + options_.master));
  std::set<Key> designed;
  for (const auto& [key, design] : designs) designed.insert(key);
  int position = 0;
  for (const PlannedRun& run : plan) {
    ++position;
    const Key key = KeyOf(run);
    if (assessed.count(key) && designs.count(key)) continue;
    if (StopRequested() ||
        (options_.stop_after_runs >= 0 && summary_.done_now >= options_.stop_after_runs)) {
      summary_.stopped = true;
      break;
    }
    LaunchAhead(plan, static_cast<size_t>(position - 1), designed);
    const auto run_start = std::chrono::steady_clock::now();
    const std::string name = RunKey(e_, run);
    auto found = designs.find(key);
    DesignRow design;
    if (found != designs.end()) {
      design = found->second;
    } else {
      design.method = std::string(MethodName(run.method));
      design.scenario = run.scenario.name;
      design.run = run.run;
      std::vector<EvaluationRow> rows;
      if (IsAutomatic(run.method)) {
        Say(absl::StrFormat("[%d/%d] %s: designing (budget %d, seed %d)", position,
                            summary_.planned, name, run.budget, run.run_seed));
        absl::Status s = Design(run, static_cast<size_t>(position - 1), design, rows);
        if (absl::IsCancelled(s)) {
          summary_.stopped = true;
          Say(absl::StrFormat("stopped during %s; it starts over on resume", name));
          break;
        }
        if (!s.ok()) return s;
      } else {
        auto controller = FixedDesign(run.method, run.scenario);
        if (!controller.ok()) return controller.status();
        design.estimated_cost = std::numeric_limits<double>::quiet_NaN();
        absl::Status s = WriteDesignFile(run, *controller, design);
        if (!s.ok()) return s;
      }
      std::string lines;
      for (const EvaluationRow& r : rows) absl::StrAppend(&lines, FormatRow(r, layout_), "\n");
      absl::Status s = AppendLines(dir_ / "evaluations.csv", lines);
      if (!s.ok()) return s;
      s = AppendLines(dir_ / "designs.csv", FormatRow(design) + "\n");
      if (!s.ok()) return s;
      designs[key] = design;
    }
    // The design's controller: the FSM string, or the genome file's contents.
    std::string controller = design.design;
    if (design.design_file.size() > 7 &&
        design.design_file.compare(design.design_file.size() - 7, 7, ".genome") == 0) {
      absl::Status s = ReadWholeFile(dir_ / design.design_file, controller);
      if (!s.ok()) return s;
    }
    auto assessment = Assess(run, controller, assessments_done[key]);
    if (!assessment.ok()) return assessment.status();
    std::string lines;
    double score_sum = 0;
    for (const AssessmentRow& a : *assessment) {
      absl::StrAppend(&lines, FormatRow(a, layout_), "\n");
      score_sum += a.score;
    }
    absl::Status s = AppendLines(dir_ / "assessment.csv", lines);
    if (!s.ok()) return s;
    assessed.insert(key);
    ++summary_.done_now;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int remaining = summary_.planned - summary_.already_done - summary_.done_now;
    // Time left, from this call's pace: the remaining design runs' budgets plus one assessment
    // per remaining run, at the simulations per second seen so far.
    std::int64_t simulations_left = 0;
    for (size_t later = position; later < plan.size(); ++later) {
      const Key k = KeyOf(plan[later]);
      if (assessed.count(k) && designs.count(k)) continue;
      simulations_left += e_.assessments +
                          (IsAutomatic(plan[later].method) && !designs.count(k) ? plan[later].budget : 0);
    }
    const std::string eta =
        summary_.simulations > 0 && elapsed > 0
            ? ", about " + FormatSeconds(simulations_left * elapsed / summary_.simulations) + " left"
            : "";
    Say(absl::StrFormat(
        "[%d/%d] %s: done in %s, assessment score %.4g (%s); %d runs left, %s elapsed%s",
        position, summary_.planned, name,
        FormatSeconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count()),
        assessment->empty() ? std::nan("") : score_sum / static_cast<double>(assessment->size()),
        e_.assessments == 1 ? absl::StrCat("seed ", run.assessment_seeds[0])
                            : absl::StrCat("mean of ", assessment->size(), " new"),
        remaining, FormatSeconds(elapsed), eta));
  }
  if (!summary_.stopped) Say(absl::StrFormat("experiment %s: complete", e_.spec.name()));
  return summary_;
}

}  // namespace

absl::StatusOr<RunSummary> RunExperiment(const Experiment& experiment, const std::string& dir,
                                         const RunOptions& options) {
  Runner runner(experiment, dir, options);
  return runner.Run();
}

}  // namespace shepherd::experiment
