// `shepherd tune`, running: the race (its experiments logged, a recovery file's answered from
// it), the test phase, and irace's --check and --only-test.
#include <algorithm>
#include <memory>

#include "absl/strings/str_cat.h"
#include "shepherd/irace/forbidden.h"
#include "shepherd/common/rng.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/engine/sampling.h"
#include "shepherd/local/irace_configurations.h"
#include "shepherd/local/irace_forbidden.h"
#include "shepherd/local/tune.h"

namespace shepherd::local {
namespace {

// The log of the run, or null when it writes none.
absl::StatusOr<std::unique_ptr<RaceLog>> OpenLog(const TuneSetup& setup) {
  if (setup.log_path.empty()) return std::unique_ptr<RaceLog>();
  auto log = RaceLog::Open(setup.log_path, setup.space);
  if (!log.ok()) return log.status();
  (*log)->Run(setup.seed, setup.job.engine().instances_size());
  return log;
}

// The seed of test instance i: one per instance, the same for every configuration (irace's).
std::uint64_t TestSeed(const TuneSetup& setup, std::size_t i) {
  return 1 + DeriveSeed(setup.seed, "test", i) % 2147483647u;
}

}  // namespace

absl::StatusOr<std::vector<TestResult>> RunTestPhase(
    const TuneSetup& setup, const std::vector<std::pair<std::uint64_t, std::string>>& configurations,
    RaceLog* log, const StopRequested& stop) {
  std::vector<TestResult> tests;
  const std::size_t n = setup.test_instances.size();
  for (const auto& [id, switches] : configurations) {
    TestResult t;
    t.configuration = id;
    t.switches = switches;
    for (std::size_t i = 0; i < n; ++i) {
      if (stop && stop()) return absl::CancelledError("stopped in the test phase");
      TargetRunnerCall call{std::to_string(id), absl::StrCat(i + 1, "t"), TestSeed(setup, i),
                            setup.test_instances[i], switches};
      TargetRunnerOutput out;
      const RecordedExperiment* recorded = nullptr;
      if (setup.recovery) {
        auto it = setup.recovery->test.find({id, call.instance_id});
        if (it != setup.recovery->test.end() && it->second.seed == call.seed &&
            it->second.instance == call.instance) {
          recorded = &it->second;
        }
      }
      if (recorded != nullptr) {
        out.cost = recorded->cost;
        out.time = recorded->time;
      } else {
        auto run = CallTargetRunner(setup.runner, call);
        if (!run.ok()) return run.status();
        out = *run;
      }
      if (log != nullptr) {
        log->Experiment(LogExperiment{0, 0, 0, id, call.instance_id, call.instance, call.seed,
                                      out.cost, out.time, switches});
      }
      t.costs.push_back(out.cost);
      t.mean += out.cost / static_cast<double>(n);
    }
    tests.push_back(std::move(t));
  }
  if (log != nullptr) {
    // The test phase's elites: by mean test cost, ties in the order tested.
    std::vector<const TestResult*> ranked;
    for (const TestResult& t : tests) ranked.push_back(&t);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const TestResult* a, const TestResult* b) { return a->mean < b->mean; });
    int rank = 0;
    for (const TestResult* t : ranked) {
      log->Elite(0, ++rank, t->configuration, t->mean, static_cast<int>(n), t->switches);
    }
  }
  return tests;
}

absl::StatusOr<TuneOutcome> RunTune(const TuneSetup& setup, const StopRequested& stop,
                                    const ProgressCallback& progress) {
  auto engine = engine::CreateEngineForJob(setup.job, engine::CreateEngine,
                                           EvaluatedBy::kTargetRunner);
  if (!engine.ok()) return engine.status();
  auto log = OpenLog(setup);
  if (!log.ok()) return log.status();
  RaceRecord record(**engine, log->get());
  TaskEvaluator evaluator = TargetRunnerEvaluator(setup.runner);
  if (setup.recovery) evaluator = ResumingEvaluator(*setup.recovery, std::move(evaluator));
  TuneOutcome outcome;
  auto design = RunEngine(
      **engine, evaluator, setup.parallel, progress,
      [&](const engine::EvaluationTask& t, const engine::EvaluationResult& r) { record.OnResult(t, r); },
      stop);
  outcome.interrupted = stop && stop();
  if (!design.ok() && !outcome.interrupted) return design.status();
  if (design.ok()) {
    record.Finish();
    outcome.design = *design;
  }
  outcome.elites = record.Elites();
  outcome.iterations = record.iterations();
  outcome.used = (*engine)->GetProgress().budget_used;
  if (!outcome.interrupted && !setup.test_instances.empty()) {
    std::vector<std::pair<std::uint64_t, std::string>> tested;
    for (int e = 0; e < setup.test_elites && e < static_cast<int>(outcome.elites.size()); ++e) {
      tested.emplace_back(outcome.elites[e].configuration, outcome.elites[e].switches);
    }
    auto tests = RunTestPhase(setup, tested, log->get(), stop);
    if (tests.ok()) {
      outcome.tests = *std::move(tests);
    } else if (stop && stop()) {
      outcome.interrupted = true;
    } else {
      return tests.status();
    }
  }
  if (*log && !(*log)->status().ok()) return (*log)->status();
  return outcome;
}

absl::Status CheckTune(const TuneSetup& setup, std::FILE* out) {
  const proto::EngineConfig& config = setup.job.engine();
  auto forbidden = ForbiddenConfigurations::Parse(
      std::vector<std::string>(config.forbidden().begin(), config.forbidden().end()), setup.space);
  if (!forbidden.ok()) return forbidden.status();
  Rng rng(DeriveSeed(setup.seed, "check", 0));
  std::vector<std::pair<std::string, std::string>> runs;  // id, command line
  for (int i = 1; i <= 2; ++i) {
    auto c = engine::SampleUniformAllowed(setup.space, *forbidden, rng);
    if (!c) return absl::InvalidArgumentError("forbiddenFile: every sampled configuration is forbidden");
    runs.emplace_back(absl::StrCat("testConfig", i), setup.space.ToCommandLine(*c));
  }
  for (int i = 0; i < config.initial_configurations_size(); ++i) {
    runs.emplace_back(std::to_string(i + 1), config.initial_configurations(i));
  }
  // irace's first instance, or one drawn when it samples instances.
  const int instances = config.instances_size();
  const int instance = setup.scenario.sample_instances ? static_cast<int>(rng.UniformInt(0, instances - 1)) : 0;
  std::fprintf(out, "# Executing targetRunner ( %zu times)...\n", runs.size());
  for (const auto& [id, switches] : runs) {
    TargetRunnerCall call{id, std::to_string(instance + 1), 1234567, config.instances(instance), switches};
    auto result = CallTargetRunner(setup.runner, call);
    if (!result.ok()) {
      std::fprintf(out, "# Error occurred while executing targetRunner:\n%s\n",
                   std::string(result.status().message()).c_str());
      return result.status();
    }
    std::fprintf(out, "# %s: cost %.10g\n", id.c_str(), result->cost);
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<TestResult>> OnlyTest(const TuneSetup& setup, const std::string& file) {
  if (setup.test_instances.empty()) {
    return absl::InvalidArgumentError(
        "--only-test: no test instances given (testInstancesFile or testInstancesDir)");
  }
  auto lines = ReadIraceConfigurations(file, setup.space);
  if (!lines.ok()) return lines.status();
  // Ids 1, 2, ... in the file's order, given before the forbidden ones are dropped (irace's).
  const auto& f = setup.job.engine().forbidden();
  const std::vector<std::string> forbidden(f.begin(), f.end());
  std::vector<std::pair<std::uint64_t, std::string>> configurations;
  int dropped = 0;
  for (std::size_t i = 0; i < lines->size(); ++i) {
    std::vector<std::string> one = {(*lines)[i]};
    auto gone = DropForbiddenConfigurations(one, forbidden, setup.space);
    if (!gone.ok()) return gone.status();
    dropped += *gone;
    if (!one.empty()) configurations.emplace_back(i + 1, one[0]);
  }
  if (dropped > 0) {
    std::fprintf(stderr, "tune: warning: some of the configurations in the configurations file "
                 "were forbidden and, thus, discarded (%d of %zu)\n", dropped, lines->size());
  }
  auto log = OpenLog(setup);
  if (!log.ok()) return log.status();
  return RunTestPhase(setup, configurations, log->get(), nullptr);
}

}  // namespace shepherd::local
