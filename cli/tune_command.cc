// shepherd tune: Iterated F-race (irace 3.5's algorithm) on any irace parameters file with an
// external target runner, run locally with K processes at a time.
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/local/irace_scenario.h"
#include "shepherd/local/local_runner.h"

namespace shepherd::cli {
namespace {

struct TuneOptions {
  std::string scenario, parameters, target_runner, instances, exec_dir;
  std::int64_t budget = 0;
  std::optional<std::uint64_t> seed;
  int parallel = 0;  // 0: the scenario's, else 1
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
  if (!o.seed) ExitWithError("--seed: required (or seed = N in the scenario): every seed is recorded");
  if (o.parallel == 0) o.parallel = 1;
  config.set_parameter_space(ReadFileOrExit(o.parameters, "--parameters"));
  if (!o.instances.empty()) {
    for (const std::string& line : InstanceLines(ReadFileOrExit(o.instances, "--instances"))) {
      config.add_instances(line);
    }
    if (config.instances_size() == 0) ExitWithError("--instances: '" + o.instances + "' lists no instance");
  }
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
  auto engine = engine::CreateEngine(engine::EngineConfigForJob(job));
  if (!engine.ok()) ExitWithError(engine.status());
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
  auto design = local::RunEngine(**engine, local::TargetRunnerEvaluator(runner, o.exec_dir),
                                 o.parallel, progress);
  if (!design.ok()) ExitWithError(design.status());
  std::printf("configuration: %" PRIu64 "\n", design->candidate);
  std::printf("mean cost: %.10g (%d runs)\n", design->estimated_cost, design->evaluations);
  std::printf("runs used: %" PRId64 " of %" PRId64 "\n", (*engine)->GetProgress().budget_used, o.budget);
  std::printf("controller: %s\n", design->controller.c_str());
}

}  // namespace

void AddTuneCommand(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Iterated F-race (irace 3.5) on an irace parameters file with a target runner");
  cmd->add_option("--scenario", options->scenario,
                  "an irace scenario file: parameterFile, trainInstancesFile/trainInstancesDir, "
                  "targetRunner, execDir, maxExperiments, seed, parallel (paths relative to the "
                  "file, as irace reads them); the flags below override it");
  cmd->add_option("--parameters", options->parameters, "irace parameters file");
  cmd->add_option("--target-runner", options->target_runner,
                  "command called as: CMD CONFIG_ID INSTANCE_ID SEED INSTANCE switches...; "
                  "the cost is the first number of the last line it prints");
  cmd->add_option("--instances", options->instances, "instances file, one a line");
  cmd->add_option("--budget", options->budget, "target-runner calls allowed");
  cmd->add_option("--seed", options->seed, "seed of the tuning run");
  cmd->add_option("--parallel", options->parallel, "target runners at a time (default 1)");
  cmd->add_option("--exec-dir", options->exec_dir, "folder the target runner runs in (default: here)");
  cmd->callback([options] { RunTune(*options); });
  cmd->footer(
      "Give either --parameters, --target-runner, --instances, --budget and --seed, or "
      "--scenario FILE (the same scenario.txt irace reads) and any of them to override it.");
}

}  // namespace shepherd::cli
