#include "shepherd/experiment/spec.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "google/protobuf/text_format.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/seeds.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/job/job_spec.h"
#include "shepherd/job/scenario_spec.h"
#include "shepherd/job/settings_proto.h"
#include "shepherd/job/text_format.h"

namespace shepherd::experiment {
namespace {
constexpr int kMaxSweepBudgets = 16;
constexpr int kMaxAssessments = 100;
}  // namespace

absl::StatusOr<Experiment> ParseExperiment(std::string_view text, std::string_view source_name) {
  const std::string source(source_name);
  Experiment e;
  if (absl::Status parsed = ParseTextFormat(text, source_name, e.spec); !parsed.ok()) {
    return parsed;
  }
  auto bad = [&](const std::string& what) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": ", what));
  };
  proto::ExperimentSpec& spec = e.spec;
  if (spec.scenarios().empty()) {
    for (const shepherd::Scenario& s : shepherd::AllScenarios()) spec.add_scenarios(shepherd::ScenarioName(s));
  }
  for (const std::string& name : spec.scenarios()) {
    ExperimentScenario scenario;
    if (IsScenarioPath(name)) {
      auto source = ReadScenarioArg(name);
      if (!source.ok()) return bad(absl::StrCat("scenarios: ", source.status().message()));
      auto world = eval::LoadScenarioWorld(source->text, name, spec.simulation());
      if (!world.ok()) return bad(absl::StrCat("scenarios: ", world.status().message()));
      scenario.name = source->name;
      scenario.paper = (*world)->paper;
      scenario.text = std::move(source->text);
      scenario.world = *std::move(world);
    } else {
      auto s = shepherd::ParseScenario(name);
      if (!s.ok()) return bad(absl::StrCat("scenarios: ", s.status().message()));
      scenario.name = shepherd::ScenarioName(*s);
      scenario.paper = *s;
    }
    for (const auto& seen : e.scenarios) {
      if (seen.name == scenario.name) return bad(absl::StrCat("scenarios: '", scenario.name, "' is listed twice"));
    }
    e.scenarios.push_back(std::move(scenario));
  }
  if (spec.methods().empty()) {
    for (Method m : {Method::kPistacchio, Method::kEvoCmy, Method::kManual, Method::kRWalk}) {
      spec.add_methods(std::string(MethodName(m)));
    }
  }
  std::vector<bool> present(4, false);
  for (const std::string& name : spec.methods()) {
    auto m = ParseMethod(name);
    if (!m.ok()) return bad(absl::StrCat("methods: ", m.status().message()));
    if (present[static_cast<int>(*m)]) return bad(absl::StrCat("methods: '", name, "' is listed twice"));
    present[static_cast<int>(*m)] = true;
  }
  for (Method m : AllMethods()) {
    if (present[static_cast<int>(m)]) e.methods.push_back(m);
  }
  if (spec.runs() == 0) spec.set_runs(10);
  if (spec.runs() < 1 || spec.runs() > 1000) return bad("runs must be in 1..1000");
  if (!spec.budgets().empty()) {
    if (spec.budget() != 0) return bad("set budget or budgets, not both");
    if (spec.budgets_size() > kMaxSweepBudgets) {
      return bad(absl::StrCat("budgets: at most ", kMaxSweepBudgets, " budgets, got ", spec.budgets_size()));
    }
    for (int i = 0; i < spec.budgets_size(); ++i) {
      const std::int64_t b = spec.budgets(i);
      if (absl::Status valid = engine::CheckBudget(b, "budgets"); !valid.ok()) {
        return bad(std::string(valid.message()));
      }
      if (i > 0 && b <= spec.budgets(i - 1)) {
        return bad(absl::StrCat("budgets must be strictly increasing: ", b, " follows ", spec.budgets(i - 1)));
      }
      e.budgets.push_back(b);
    }
  } else {
    if (spec.budget() == 0) spec.set_budget(100000);
    if (spec.budget() < 1) return bad("budget must be >= 1");
    e.budgets.push_back(spec.budget());
  }
  if (spec.assessments_per_design() < 0 || spec.assessments_per_design() > kMaxAssessments) {
    return bad(absl::StrCat("assessments_per_design must be in 1..", kMaxAssessments));
  }
  // Not written back into the spec: the canonical text of an experiment without the field
  // stays what it was (a folder's experiment.txtpb decides whether a run may resume).
  e.assessments = std::max(1, spec.assessments_per_design());
  e.sweep_layout = !spec.budgets().empty() || e.assessments > 1;
  if (spec.confidence() == 0.0) spec.set_confidence(0.95);
  if (!(spec.confidence() > 0.0 && spec.confidence() < 1.0)) return bad("confidence must be in (0, 1)");
  if (spec.seed() != ClampSeedForExport(spec.seed())) return bad("seed must be below 2^53");
  e.runs = spec.runs();
  e.budget = e.budgets.back();
  e.confidence = spec.confidence();
  e.settings = SimulationSettingsFromProto(spec.simulation());
  absl::Status settings = ValidateSimulationSettings(e.settings);
  if (!settings.ok()) return bad(std::string(settings.message()));
  for (const ExperimentScenario& s : e.scenarios) {
    if (!s.paper && present[static_cast<int>(Method::kManual)]) {
      return bad(absl::StrCat("methods: manual has a design for the paper's nine scenarios only, not for '",
                              s.name, "'"));
    }
  }
  return e;
}

absl::StatusOr<Experiment> LoadExperimentFile(const std::string& path) {
  auto text = ReadBoundedFile(path, "experiment file");
  if (!text.ok()) return text.status();
  return ParseExperiment(*text, path);
}

std::string CanonicalText(const Experiment& experiment) {
  std::string text;
  google::protobuf::TextFormat::PrintToString(experiment.spec, &text);
  return text;
}

bool ExtendsSweep(const Experiment& now, const Experiment& before) {
  if (before.spec.budgets().empty() || now.spec.budgets().empty()) return false;
  for (std::int64_t b : before.budgets) {
    if (std::find(now.budgets.begin(), now.budgets.end(), b) == now.budgets.end()) return false;
  }
  proto::ExperimentSpec widened = before.spec;
  *widened.mutable_budgets() = now.spec.budgets();
  std::string a, b;
  google::protobuf::TextFormat::PrintToString(widened, &a);
  google::protobuf::TextFormat::PrintToString(now.spec, &b);
  return a == b;
}

std::uint64_t DesignRunSeed(const Experiment& e, Method m, const ExperimentScenario& s, int run) {
  return ClampSeedForExport(DeriveSeed(
      e.spec.seed(), absl::StrCat("run/", MethodName(m), "/", s.name), run));
}

std::uint64_t EngineSeed(std::uint64_t run_seed) { return engine::EngineSeedForJob(run_seed); }

std::uint64_t AssessmentSeed(const Experiment& e, const ExperimentScenario& s, int index) {
  return ClampSeedForExport(
      DeriveSeed(e.spec.seed(), absl::StrCat("assess/", s.name), index));
}

int AssessmentIndex(const Experiment& e, int run, int assessment) {
  return (run - 1) * e.assessments + assessment;
}

std::vector<PlannedRun> Plan(const Experiment& e) {
  std::vector<PlannedRun> plan;
  for (int run = 1; run <= e.runs; ++run) {
    for (size_t b = 0; b < e.budgets.size(); ++b) {
      for (const ExperimentScenario& s : e.scenarios) {
        for (Method m : e.methods) {
          const bool automatic = IsAutomatic(m);
          if (!automatic && b > 0) continue;
          PlannedRun p{m, s, run, automatic ? e.budgets[b] : 0,
                       automatic ? DesignRunSeed(e, m, s, run) : 0, {}};
          for (int a = 1; a <= e.assessments; ++a) {
            p.assessment_seeds.push_back(AssessmentSeed(e, s, AssessmentIndex(e, run, a)));
          }
          plan.push_back(std::move(p));
        }
      }
    }
  }
  return plan;
}

proto::Method JobMethod(Method automatic) {
  return automatic == Method::kPistacchio ? proto::METHOD_PISTACCHIO : proto::METHOD_EVOCMY;
}

proto::JobSpec JobSpecFor(const Experiment& e, const PlannedRun& run) {
  proto::JobSpec job;
  job.set_name(absl::StrCat(e.spec.name(), "/", RunKey(e, run)));
  job.set_method(JobMethod(run.method));
  job.set_scenario(run.scenario.name);
  job.set_scenario_text(run.scenario.text);
  job.set_budget(run.budget);
  job.set_seed(run.run_seed);
  *job.mutable_engine()->mutable_frace() = e.spec.frace();
  *job.mutable_engine()->mutable_evolution() = e.spec.evolution();
  *job.mutable_simulation() = e.spec.simulation();
  return job;
}

proto::EngineConfig EngineConfigFor(const Experiment& e, const PlannedRun& run) {
  return engine::EngineConfigForJob(JobSpecFor(e, run));
}

absl::StatusOr<std::string> FixedDesign(Method m, const ExperimentScenario& s) {
  if (m == Method::kRWalk) return std::string(control::kRWalkFsmString);
  if (m == Method::kManual) {
    if (!s.paper) return absl::InvalidArgumentError("manual: no design for '" + s.name + "'");
    auto design = control::ManualDesignFor(*s.paper);
    if (!design.ok()) return design.status();
    return design->fsm_string;
  }
  return absl::InvalidArgumentError(
      absl::StrCat(MethodName(m), " designs by running its engine, it has no fixed design"));
}

std::string RunKey(Method m, const ExperimentScenario& s, int run) {
  return absl::StrCat(MethodName(m), "-", s.name, "-", run);
}

std::string RunKey(const Experiment& e, const PlannedRun& run) {
  if (!e.sweep_layout || !IsAutomatic(run.method)) return RunKey(run.method, run.scenario, run.run);
  return absl::StrCat(MethodName(run.method), "-", run.scenario.name, "-b",
                      run.budget, "-", run.run);
}

}  // namespace shepherd::experiment
