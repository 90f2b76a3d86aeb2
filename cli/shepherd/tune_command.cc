// shepherd tune: Iterated F-race (irace 3.5's algorithm) on any irace parameters file with an
// external target runner, run locally with K processes at a time.
#include <cerrno>
#include <cinttypes>
#include <cstring>
#include <memory>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"
#include "commands.h"
#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/local/irace_configurations.h"
#include "shepherd/local/irace_forbidden.h"
#include "shepherd/local/irace_scenario.h"
#include "shepherd/json/json.h"
#include "shepherd/local/local_runner.h"
#include "shepherd/local/race_record.h"

namespace shepherd::cli {
namespace {

struct TuneOptions {
  std::string scenario, parameters, target_runner, instances, exec_dir, test_instances, log,
      configurations, forbidden;
  std::int64_t budget = 0;
  std::optional<std::uint64_t> seed;
  int parallel = 0;  // 0: the scenario's, else 1
  int test_elites = 0;  // 0: the scenario's testNbElites, else 1
  bool json = false;
};

// irace's logFile default is R data; the race log is JSON lines, so "X.Rdata" becomes "X.jsonl".
std::string RaceLogPath(std::string path) {
  const std::string rdata = ".Rdata";
  if (path.size() > rdata.size() && path.compare(path.size() - rdata.size(), rdata.size(), rdata) == 0) {
    path.replace(path.size() - rdata.size(), rdata.size(), ".jsonl");
  }
  return path;
}

struct TestResult {
  std::uint64_t configuration = 0;
  std::vector<double> costs;  // per test instance
  double mean = 0.0;
};

// A path with a folder part made absolute (the target runner may run in another folder); a bare
// command name is left for PATH.
std::string Absolute(const std::string& path) {
  if (path.find('/') == std::string::npos) return path;
  return std::filesystem::absolute(path).lexically_normal().string();
}

std::string ReadFileOrExit(const std::string& path, const char* flag) {
  return ValueOrExit(ReadBoundedFile(path, flag));
}

// irace's instance files: one instance a line; blank lines and '#' comments skipped.
std::vector<std::string> InstanceLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    out.push_back(line.substr(first, last - first + 1));
  }
  return out;
}

void RunTune(TuneOptions o) {
  proto::JobSpec job;  // the tuning as a job: engine::EngineConfigForJob makes its engine
  job.set_method(proto::METHOD_IRACE);
  proto::EngineConfig& config = *job.mutable_engine();
  std::vector<std::string> test_instances;
  if (!o.scenario.empty()) {
    // The scenario's settings, under the flags given (a flag wins).
    auto scenario = local::ReadIraceScenario(o.scenario);
    if (!scenario.ok()) ExitWithError(scenario.status());
    if (o.parameters.empty()) o.parameters = scenario->parameter_file;
    if (o.target_runner.empty()) o.target_runner = scenario->target_runner;
    if (o.exec_dir.empty()) o.exec_dir = scenario->exec_dir;
    if (o.budget == 0 && scenario->max_experiments) o.budget = *scenario->max_experiments;
    if (!o.seed && scenario->seed) o.seed = scenario->seed;
    if (o.parallel == 0 && scenario->parallel) o.parallel = *scenario->parallel;
    if (o.log.empty()) o.log = scenario->log_file;
    if (o.configurations.empty()) o.configurations = scenario->configurations_file;
    if (o.forbidden.empty()) o.forbidden = scenario->forbidden_file;
    if (o.test_elites == 0 && scenario->test_nb_elites) o.test_elites = *scenario->test_nb_elites;
    proto::IteratedFRaceOptions& f = *config.mutable_frace();
    if (scenario->digits) f.set_digits(*scenario->digits);
    if (scenario->first_test) f.set_first_test(*scenario->first_test);
    if (scenario->each_test) f.set_each_test(*scenario->each_test);
    if (scenario->mu) f.set_mu(*scenario->mu);
    if (scenario->min_survivors) f.set_min_survivors(*scenario->min_survivors);
    if (scenario->nb_iterations) f.set_iterations(*scenario->nb_iterations);
    if (scenario->elitist_new_instances) f.set_elitist_new_instances(*scenario->elitist_new_instances);
    if (scenario->confidence) f.set_confidence(*scenario->confidence);
    if (o.test_instances.empty()) {
      auto tests = local::ReadIraceTestInstances(*scenario);
      if (!tests.ok()) ExitWithError(std::string(o.scenario) + ": " + std::string(tests.status().message()));
      test_instances = *tests;
    }
    if (o.instances.empty()) {
      auto instances = local::ReadIraceInstances(*scenario);
      if (!instances.ok()) ExitWithError(std::string(o.scenario) + ": " +
                                         std::string(instances.status().message()));
      for (const std::string& instance : *instances) config.add_instances(instance);
    }
  }
  if (o.parameters.empty()) ExitWithError("--parameters: required (or --scenario with parameterFile)");
  if (o.target_runner.empty()) ExitWithError("--target-runner: required (or --scenario)");
  if (o.instances.empty() && config.instances_size() == 0) {
    ExitWithError("--instances: required (or --scenario with trainInstancesFile)");
  }
  if (!o.seed) {
    // irace's seed = NA: one drawn at random, and said, so that the run can be repeated.
    o.seed = std::random_device{}() & 0x7fffffffu;
    std::fprintf(stderr, "tune: no seed given: drawn at random, --seed %" PRIu64 " repeats this run\n", *o.seed);
  }
  if (o.parallel == 0) o.parallel = 1;
  config.set_parameter_space(ReadFileOrExit(o.parameters, "--parameters"));
  const int digits = config.frace().digits() > 0 ? config.frace().digits() : 4;
  if (!o.forbidden.empty()) {
    for (std::string& e : ValueOrExit(local::ReadIraceForbidden(o.forbidden, config.parameter_space(), digits))) {
      config.add_forbidden(std::move(e));
    }
  }
  if (!o.configurations.empty()) {
    std::vector<std::string> initial =
        ValueOrExit(local::ReadIraceConfigurations(o.configurations, config.parameter_space(), digits));
    const std::size_t given = initial.size();
    const std::vector<std::string> forbidden(config.forbidden().begin(), config.forbidden().end());
    const int dropped = ValueOrExit(
        local::DropForbiddenConfigurations(initial, forbidden, config.parameter_space(), digits));
    if (dropped > 0) {
      // irace 3.5 discards them with this warning, and so does tune.
      std::fprintf(stderr, "tune: warning: %d of the %zu initial configurations were forbidden and, "
                   "thus, discarded\n", dropped, given);
    }
    for (std::string& c : initial) config.add_initial_configurations(std::move(c));
  }
  if (!o.instances.empty()) {
    for (const std::string& line : InstanceLines(ReadFileOrExit(o.instances, "--instances"))) {
      config.add_instances(line);
    }
    if (config.instances_size() == 0) ExitWithError("--instances: '" + o.instances + "' lists no instance");
  }
  if (!o.test_instances.empty()) {
    test_instances = InstanceLines(ReadFileOrExit(o.test_instances, "--test-instances"));
    if (test_instances.empty()) ExitWithError("--test-instances: '" + o.test_instances + "' lists no instance");
  }
  if (o.test_elites < 0) ExitWithError("--test-elites: must be at least 1");
  if (o.test_elites == 0) o.test_elites = 1;
  if (o.budget <= 0) {
    ExitWithError("--budget: must be a positive number of target-runner calls (or maxExperiments "
                  "in the scenario)");
  }
  if (o.parallel < 1) ExitWithError("--parallel: must be at least 1");
  if (!o.exec_dir.empty() && !std::filesystem::is_directory(o.exec_dir)) {
    ExitWithError("--exec-dir: '" + o.exec_dir + "' is not a folder");
  }
  job.set_budget(o.budget);
  job.set_seed(*o.seed);
  auto engine = engine::CreateEngineForJob(job, engine::CreateEngine, EvaluatedBy::kTargetRunner);
  if (!engine.ok()) ExitWithError(engine.status());
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> log(nullptr, &std::fclose);
  if (!o.log.empty()) {
    const std::string path = RaceLogPath(o.log);
    log.reset(std::fopen(path.c_str(), "w"));
    if (!log) ExitWithError("logFile: cannot write '" + path + "': " + std::strerror(errno));
  }
  local::RaceRecord record(**engine, log.get());
  int last_iteration = -1;
  std::int64_t last_reported = 0;
  auto progress = [&](const engine::Progress& p) {
    if (p.iteration == last_iteration && p.results - last_reported < std::max<std::int64_t>(1, p.budget / 20)) return;
    last_iteration = p.iteration;
    last_reported = p.results;
    std::fprintf(stderr, "tune: iteration %d, %" PRId64 "/%" PRId64 " runs", p.iteration, p.results, p.budget);
    if (p.best) std::fprintf(stderr, ", best %" PRIu64 " (mean cost %.6g)", p.best->candidate, p.best->estimated_cost);
    std::fprintf(stderr, "\n");
  };
  const std::string runner = o.exec_dir.empty() ? o.target_runner : Absolute(o.target_runner);
  const local::TaskEvaluator evaluator = local::TargetRunnerEvaluator(runner, o.exec_dir);
  auto design = local::RunEngine(
      **engine, evaluator, o.parallel, progress,
      [&](const engine::EvaluationTask& t, const engine::EvaluationResult& r) { record.OnResult(t, r); });
  if (!design.ok()) ExitWithError(design.status());
  record.Finish();
  const std::vector<local::EliteSummary> elites = record.Elites();
  const std::int64_t used = (*engine)->GetProgress().budget_used;

  // The test phase (irace's testing): the best testNbElites elites on every test instance.
  std::vector<TestResult> tests;
  std::int64_t test_runs = 0;
  for (int e = 0; e < o.test_elites && e < static_cast<int>(elites.size()) && !test_instances.empty(); ++e) {
    TestResult t;
    t.configuration = elites[e].configuration;
    for (std::size_t i = 0; i < test_instances.size(); ++i) {
      engine::EvaluationTask task;
      task.id = static_cast<std::uint64_t>(++test_runs);
      task.candidate = elites[e].configuration;
      task.controller = elites[e].switches;
      task.instance_position = static_cast<int>(i);
      task.instance = test_instances[i];
      // One seed per test instance, the same for every elite (irace's test seeds).
      task.seed = 1 + DeriveSeed(*o.seed, "test", i) % 2147483647u;
      auto r = evaluator(task);
      if (!r.ok()) ExitWithError(r.status());
      record.OnTest(task, r->cost);
      t.costs.push_back(r->cost);
      t.mean += r->cost / static_cast<double>(test_instances.size());
    }
    tests.push_back(std::move(t));
  }
  if (log && std::fflush(log.get()) != 0) ExitWithError("logFile: cannot write '" + RaceLogPath(o.log) + "'");

  if (o.json) {
    std::string out = "{\"elites\":[";
    for (std::size_t i = 0; i < elites.size(); ++i) {
      absl::StrAppend(&out, i ? "," : "", "{\"configuration\":", elites[i].configuration,
                      ",\"mean_cost\":", json::Number(elites[i].mean_cost),
                      ",\"instances\":", elites[i].instances,
                      ",\"switches\":", json::String(elites[i].switches), "}");
    }
    absl::StrAppend(&out, "],\"iterations\":", record.iterations(), ",\"runs_used\":", used,
                    ",\"budget\":", o.budget, ",\"seed\":", *o.seed, ",\"test_runs\":", test_runs, ",\"test\":[");
    for (std::size_t i = 0; i < tests.size(); ++i) {
      absl::StrAppend(&out, i ? "," : "", "{\"configuration\":", tests[i].configuration,
                      ",\"mean_cost\":", json::Number(tests[i].mean), ",\"costs\":[");
      for (std::size_t k = 0; k < tests[i].costs.size(); ++k) {
        absl::StrAppend(&out, k ? "," : "", json::Number(tests[i].costs[k]));
      }
      out += "]}";
    }
    std::printf("%s]}\n", out.c_str());
    return;
  }
  // irace's final report: the elites, best first, then as command lines.
  if (!elites.empty()) {
    std::printf("Best-so-far configuration: %" PRIu64 " mean value: %.10g\n", elites[0].configuration,
                elites[0].mean_cost);
  }
  std::printf("# Iterations: %d\n# experimentsUsedSoFar: %" PRId64 "\n# remainingBudget: %" PRId64 "\n",
              record.iterations(), used, o.budget - used);
  std::printf("# Best configurations (first number is the configuration ID; listed from best to "
              "worst according to the sum of ranks):\n");
  std::printf("%8s %16s %9s\n", ".ID.", "mean value", "instances");
  for (const local::EliteSummary& e : elites) {
    std::printf("%8" PRIu64 " %16.10g %9d\n", e.configuration, e.mean_cost, e.instances);
  }
  std::printf("# Best configurations as commandlines (first number is the configuration ID; same "
              "order as above):\n");
  for (const local::EliteSummary& e : elites) std::printf("%" PRIu64 "  %s\n", e.configuration, e.switches.c_str());
  if (!tests.empty()) {
    std::printf("# Testing of elite configurations: %zu\n# Testing results (column number is "
                "configuration ID):\n   ", tests.size());
    for (const TestResult& t : tests) std::printf(" %14" PRIu64, t.configuration);
    std::printf("\n");
    for (std::size_t i = 0; i < test_instances.size(); ++i) {
      std::printf("%-3s", (std::to_string(i + 1) + "t").c_str());
      for (const TestResult& t : tests) std::printf(" %14.10g", t.costs[i]);
      std::printf("\n");
    }
    std::printf("%-3s", "mean");
    for (const TestResult& t : tests) std::printf(" %14.10g", t.mean);
    std::printf("\n");
  }
  std::printf("configuration: %" PRIu64 "\n", design->candidate);
  std::printf("mean cost: %.10g (%d runs)\n", design->estimated_cost, design->evaluations);
  std::printf("runs used: %" PRId64 " of %" PRId64 "\n", used, o.budget);
  std::printf("seed: %" PRIu64 "\n", *o.seed);
  if (test_runs > 0) std::printf("test runs: %" PRId64 " (not counted in the budget)\n", test_runs);
  std::printf("controller: %s\n", design->controller.c_str());
}

}  // namespace

void AddTuneCommand(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Iterated F-race (irace 3.5) on an irace parameters file with a target runner");
  cmd->add_option("--scenario", options->scenario,
                  "an irace 3.5 scenario file (paths relative to the file, as irace reads them): every "
                  "setting at its default, and parameterFile, train/testInstancesFile/Dir, "
                  "targetRunner, execDir, maxExperiments, seed, parallel, digits, firstTest, "
                  "eachTest, mu, confidence, minNbSurvival, nbIterations, elitistNewInstances, "
                  "testNbElites, logFile, configurationsFile, forbiddenFile; the flags below override it");
  cmd->add_option("--parameters", options->parameters, "irace parameters file");
  cmd->add_option("--target-runner", options->target_runner,
                  "command called as: CMD CONFIG_ID INSTANCE_ID SEED INSTANCE switches...; "
                  "the cost is the first number of the last line it prints");
  cmd->add_option("--instances", options->instances, "instances file, one a line");
  cmd->add_option("--budget", options->budget, "target-runner calls allowed");
  cmd->add_option("--seed", options->seed, "seed of the tuning run (none: one drawn at random and printed, as irace)");
  cmd->add_option("--parallel", options->parallel, "target runners at a time (default 1)");
  cmd->add_option("--exec-dir", options->exec_dir, "folder the target runner runs in (default: here)");
  cmd->add_option("--test-instances", options->test_instances,
                  "test instances file: after the race, the best --test-elites elites run on each");
  cmd->add_option("--test-elites", options->test_elites, "elites tested (irace's testNbElites; default 1)");
  cmd->add_option("--configurations", options->configurations,
                  "initial configurations of the first race (irace's configurationsFile: a table, "
                  "a header of parameter names, one configuration a line, NA if inactive)");
  cmd->add_option("--forbidden", options->forbidden,
                  "forbidden configurations (irace's forbiddenFile): R logical expressions over "
                  "parameter names, one a line; never sampled, and initial ones discarded");
  cmd->add_option("--log", options->log,
                  "write the race log here, one JSON object a line (irace's logFile; a .Rdata name "
                  "becomes .jsonl)");
  cmd->add_flag("--json", options->json, "print the elites, budget use and test results as one JSON object");
  cmd->callback([options] { RunTune(*options); });
  cmd->footer(
      "Give either --parameters, --target-runner, --instances, --budget and --seed, or "
      "--scenario FILE (the same scenario.txt irace reads) and any of them to override it.");
}

}  // namespace shepherd::cli
