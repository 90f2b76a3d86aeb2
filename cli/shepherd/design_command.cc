// shepherd design: a whole design run (Pistacchio's Iterated F-race or EvoCMY's evolution) in
// this process, on simulator threads. Progress on stderr; the design and its cost on stdout.
#include <cinttypes>
#include <cstdio>
#include <string>
#include <thread>

#include "cli_util.h"
#include "commands.h"
#include "progress_line.h"
#include "shepherd/json/json.h"
#include "fsm_dot.h"
#include "scenario_arg.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"
#include "shepherd/experiment/spec.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/local/local_runner.h"
#include "shepherd/common/scenario.h"
#include "shepherd/report/method.h"

namespace shepherd::cli {
namespace {

struct DesignOptions {
  std::string method, scenario;
  std::int64_t budget = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  bool json = false;
  std::string dot_path;  // --dot: the FSM as a Graphviz file
  std::string svg_path;  // --svg: the FSM drawn (Graphviz in-process)
};

// --method, by the one parser of method names (experiment::ParseMethod): an automatic one.
experiment::Method DesignMethodOrExit(const std::string& name) {
  auto method = experiment::ParseMethod(name);
  if (!method.ok() || !experiment::IsAutomatic(*method)) {
    ExitWithError("--method: '" + name + "' is not pistacchio or evocmy");
  }
  return *method;
}

void RunDesign(const DesignOptions& o) {
  const experiment::Method method = DesignMethodOrExit(o.method);
  proto::JobSpec job;  // the run as a job, so that `shepherd submit` of it runs the same engine
  job.set_method(experiment::JobMethod(method));
  auto scenario = ResolveScenarioArg(o.scenario);
  if (!scenario.ok()) ExitWithError(scenario.status());
  if (absl::Status b = engine::CheckBudget(o.budget, "--budget"); !b.ok()) ExitWithError(b);
  if (o.seed != ClampSeedForExport(o.seed)) ExitWithError("--seed: must be below 2^53");
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  job.set_scenario(scenario->name);
  job.set_scenario_text(scenario->text);
  job.set_budget(o.budget);
  job.set_seed(o.seed);
  auto engine = engine::CreateEngineForJob(job);
  if (!engine.ok()) ExitWithError(engine.status());
  ProgressLine line;
  auto progress = [&](const engine::Progress& p) {
    if (!line.Due(p)) return;
    std::fprintf(stderr, "design: %s %d, %" PRId64 "/%" PRId64 " simulations",
                 method == experiment::Method::kEvoCmy ? "generation" : "iteration", p.iteration, p.results, p.budget);
    if (p.best) std::fprintf(stderr, ", best mean cost %.6g", p.best->estimated_cost);
    std::fprintf(stderr, "\n");
  };
  const local::TaskEvaluator evaluator = scenario->world ? local::SimulatorEvaluator(scenario->world)
                                                         : local::SimulatorEvaluator();
  auto design = local::RunEngine(**engine, evaluator, threads, progress);
  if (!design.ok()) ExitWithError(design.status());
  if (!o.dot_path.empty()) {
    WriteFsmDotOrExit(design->controller, o.dot_path);
    if (o.dot_path == "-") return;  // stdout holds the graph alone
  }
  if (!o.svg_path.empty()) {
    WriteFsmSvgOrExit(design->controller, o.svg_path);
    if (o.svg_path == "-") return;  // stdout holds the drawing alone
  }
  const std::int64_t used = (*engine)->GetProgress().budget_used;
  if (o.json) {
    std::printf("{\"method\": %s, \"scenario\": %s, \"budget\": %" PRId64 ", \"seed\": %" PRIu64
                ", \"simulations\": %" PRId64 ", \"estimated_cost\": %s, \"evaluations\": %d, "
                "\"controller\": %s}\n",
                json::String(o.method).c_str(), json::String(scenario->name).c_str(), o.budget,
                o.seed, used, Exact17g(design->estimated_cost).c_str(), design->evaluations,
                json::String(design->controller).c_str());
  } else {
    std::printf("method: %s\nscenario: %s\nsimulations: %" PRId64 " of %" PRId64 "\n", o.method.c_str(),
                scenario->name.c_str(), used, o.budget);
    std::printf("mean cost: %.10g (%d simulations of the design)\n", design->estimated_cost, design->evaluations);
    std::printf("controller: %s\n", design->controller.c_str());
  }
}

}  // namespace

void AddDesignCommand(CLI::App& app) {
  auto options = std::make_shared<DesignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Design a controller in this process: Pistacchio (Iterated F-race) or EvoCMY (evolution)");
  cmd->add_option("--method", options->method, "pistacchio or evocmy")->required();
  cmd->add_option("--scenario", options->scenario,
                  "MISSION-SHEEP, e.g. herding-c2, or a scenario file (docs/scenarios.md)")
      ->required();
  cmd->add_option("--budget", options->budget, "simulations allowed")->required();
  cmd->add_option("--seed", options->seed, "seed of the design run")->required();
  cmd->add_option("--threads", options->threads, "simulation threads (default: all cores)");
  cmd->add_flag("--json", options->json, "print the result as one JSON object");
  cmd->add_option("--dot", options->dot_path,
                  "also write a Pistacchio design as a Graphviz graph to FILE ('-': stdout)");
  cmd->add_option("--svg", options->svg_path,
                  "also draw a Pistacchio design as a state machine in SVG to FILE ('-': stdout; "
                  "Graphviz's library, no `dot` needed)");
  cmd->callback([options] {
    const bool fsm = DesignMethodOrExit(options->method) == experiment::Method::kPistacchio;
    if (!options->dot_path.empty() && !fsm) {
      ExitWithError("--dot: only a Pistacchio design is a finite-state machine");
    }
    if (!options->svg_path.empty() && !fsm) {
      ExitWithError("--svg: only a Pistacchio design is a finite-state machine");
    }
    RunDesign(*options);
  });
}

}  // namespace shepherd::cli
