// shepherd tune: Iterated F-race (irace 3.5's algorithm) on any irace parameters file with an
// external target runner, run locally with K processes at a time.
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"
#include "shepherd/local/local_runner.h"

namespace shepherd::cli {
namespace {

struct TuneOptions {
  std::string parameters, target_runner, instances;
  std::int64_t budget = 0;
  std::uint64_t seed = 0;
  int parallel = 1;
};

std::string ReadFileOrExit(const std::string& path, const char* flag) {
  std::ifstream in(path);
  if (!in) ExitWithError(std::string(flag) + ": cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

void RunTune(const TuneOptions& o) {
  proto::EngineConfig config;
  config.set_method(proto::METHOD_IRACE);
  config.set_parameter_space(ReadFileOrExit(o.parameters, "--parameters"));
  for (const std::string& line : InstanceLines(ReadFileOrExit(o.instances, "--instances"))) {
    config.add_instances(line);
  }
  if (config.instances_size() == 0) ExitWithError("--instances: '" + o.instances + "' lists no instance");
  if (o.budget <= 0) ExitWithError("--budget: must be a positive number of target-runner calls");
  if (o.parallel < 1) ExitWithError("--parallel: must be at least 1");
  config.set_budget(o.budget);
  config.set_seed(DeriveSeed(o.seed, "engine", 0));
  auto engine = engine::CreateEngine(config);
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
  auto design = local::RunEngine(**engine, local::TargetRunnerEvaluator(o.target_runner), o.parallel, progress);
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
  cmd->add_option("--parameters", options->parameters, "irace parameters file")->required();
  cmd->add_option("--target-runner", options->target_runner,
                  "command called as: CMD CONFIG_ID INSTANCE_ID SEED INSTANCE switches...; "
                  "the cost is the first number of the last line it prints")->required();
  cmd->add_option("--instances", options->instances, "instances file, one a line")->required();
  cmd->add_option("--budget", options->budget, "target-runner calls allowed")->required();
  cmd->add_option("--seed", options->seed, "seed of the tuning run")->required();
  cmd->add_option("--parallel", options->parallel, "target runners at a time (default 1)");
  cmd->callback([options] { RunTune(*options); });
}

}  // namespace shepherd::cli
