// Experiment specs (configs/experiments/*.txtpb) and the plan they stand for: which design
// runs and assessments there are, and every seed (SPEC 8; docs/experiments.md).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/engine.pb.h"
#include "shepherd/experiment.pb.h"
#include "shepherd/job.pb.h"
#include "shepherd/sim/episode.h"
#include "shepherd/common/scenario.h"
#include "shepherd/eval/scenario_world.h"
#include "shepherd/report/method.h"

namespace shepherd::experiment {

// A scenario of an experiment: one of the paper's nine by name, or a scenario file
// (docs/scenarios.md) with its world built with the experiment's simulation settings.
struct ExperimentScenario {
  std::string name;                          // the nine's name, or the file's `name`
  std::optional<shepherd::Scenario> paper;   // when `name` is one of the nine
  std::string text;                          // a file's text (empty for a name)
  std::shared_ptr<const eval::ScenarioWorld> world;  // a file's world (null for a name)
};

// A validated spec with its defaults applied.
struct Experiment {
  proto::ExperimentSpec spec;         // as given, defaults filled in
  std::vector<ExperimentScenario> scenarios;
  std::vector<Method> methods;        // display order
  int runs = 10;
  std::int64_t budget = 100000;       // the largest of `budgets`
  std::vector<std::int64_t> budgets;  // the design budgets, increasing; {budget} without a sweep
  int assessments = 1;                // assessments_per_design
  // The results folder's tables carry the budget and assessment columns (results.h,
  // TableLayout::kSweep): set by `budgets` or assessments_per_design > 1. Without it the
  // folder is exactly what it was before sweeps existed.
  bool sweep_layout = false;
  double confidence = 0.95;
  sim::SimulationSettings settings;
};

// `scenarios` are names of the nine or paths of scenario files (relative to the working
// directory). Errors: InvalidArgument naming `source_name` with the line and column of a syntax
// error, a scenario file's own error, or the invalid field ("scenarios: 'x' ...", "runs must be >= 1", "budgets must be strictly
// increasing ...").
absl::StatusOr<Experiment> ParseExperiment(std::string_view text, std::string_view source_name);
absl::StatusOr<Experiment> LoadExperimentFile(const std::string& path);
// The spec in canonical text form (what the results folder keeps as experiment.txtpb).
std::string CanonicalText(const Experiment& experiment);
// True when `now` is the sweep `before` with budgets added (every budget of `before` kept, all
// else equal): its folder can grow into `now`'s, since no seed depends on the budget list.
bool ExtendsSweep(const Experiment& now, const Experiment& before);

// Seeds (all kept below 2^53, seeds.h):
//   design run r of method m on scenario s: DeriveSeed(seed, "run/<m>/<s>", r); it plays the
//     role of a job's seed: the engine's generator is DeriveSeed(run seed, "engine", 0), as
//     for `shepherd submit` (engine::EngineConfigForJob), so --local and --master agree.
//     The same at every budget of a sweep (common random numbers: budgets differ by budget).
//   assessment a (1..A = assessments_per_design) of run r on scenario s: index i = (r-1) A + a,
//     seed DeriveSeed(seed, "assess/<s>", i), shared by every method and budget (paired
//     observations; fresh: no engine ever draws it). A = 1 gives i = r, as before sweeps.
std::uint64_t DesignRunSeed(const Experiment& e, Method m, const ExperimentScenario& s, int run);
std::uint64_t EngineSeed(std::uint64_t run_seed);
std::uint64_t AssessmentSeed(const Experiment& e, const ExperimentScenario& s, int index);
int AssessmentIndex(const Experiment& e, int run, int assessment);

// One row of the plan: design run `run` (1-based) of `method` on `scenario` at `budget`; for
// manual and rwalk there is no design process, and `run` numbers the assessment rounds.
struct PlannedRun {
  Method method;
  ExperimentScenario scenario;
  int run = 1;
  std::int64_t budget = 0;            // simulations of the design run; 0 for manual and rwalk
  std::uint64_t run_seed = 0;         // 0 for manual and rwalk
  std::vector<std::uint64_t> assessment_seeds;  // one per assessment (assessments_per_design)
};
// Runs in the order they are carried out: run 1 of every budget (increasing), scenario and
// method, then run 2, ... (so a partial experiment has every scenario). Manual and rwalk appear
// once a run, with the first budget.
std::vector<PlannedRun> Plan(const Experiment& e);

// The job method of an automatic method (Pistacchio, EvoCMY): METHOD_PISTACCHIO, METHOD_EVOCMY.
proto::Method JobMethod(Method automatic);

// The job of an automatic design run: the run's seed as the job's seed, the experiment's
// engine options and simulation settings. `--master` submits it; a local run gives it to
// EngineConfigFor, so both run the same engine.
proto::JobSpec JobSpecFor(const Experiment& e, const PlannedRun& run);
// The engine configuration of an automatic design run: engine::EngineConfigForJob(JobSpecFor).
proto::EngineConfig EngineConfigFor(const Experiment& e, const PlannedRun& run);

// The controller of a manual or rwalk design (the manual FSM of the scenario, R-Walk's FSM).
// Manual: the paper's nine only.
absl::StatusOr<std::string> FixedDesign(Method m, const ExperimentScenario& s);

// Key of a run in file names and tables: "<method>-<scenario>-<run>", e.g. "evocmy-herding-c2-3";
// an automatic run of a sweep-layout experiment: "<method>-<scenario>-b<budget>-<run>".
std::string RunKey(Method m, const ExperimentScenario& s, int run);
std::string RunKey(const Experiment& e, const PlannedRun& run);

}  // namespace shepherd::experiment
