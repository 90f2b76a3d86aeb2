#include "shepherd/experiment/spec.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "google/protobuf/text_format.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/seeds.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/job/settings_proto.h"
#include "shepherd/job/text_format.h"

namespace shepherd::experiment {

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
    auto s = shepherd::ParseScenario(name);
    if (!s.ok()) return bad(absl::StrCat("scenarios: ", s.status().message()));
    for (const auto& seen : e.scenarios) {
      if (seen == *s) return bad(absl::StrCat("scenarios: '", name, "' is listed twice"));
    }
    e.scenarios.push_back(*s);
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
  if (spec.budget() == 0) spec.set_budget(100000);
  if (spec.budget() < 1) return bad("budget must be >= 1");
  if (spec.confidence() == 0.0) spec.set_confidence(0.95);
  if (!(spec.confidence() > 0.0 && spec.confidence() < 1.0)) return bad("confidence must be in (0, 1)");
  if (spec.seed() != ClampSeedForExport(spec.seed())) return bad("seed must be below 2^53");
  e.runs = spec.runs();
  e.budget = spec.budget();
  e.confidence = spec.confidence();
  e.settings = SimulationSettingsFromProto(spec.simulation());
  absl::Status settings = ValidateSimulationSettings(e.settings);
  if (!settings.ok()) return bad(std::string(settings.message()));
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

std::uint64_t DesignRunSeed(const Experiment& e, Method m, const shepherd::Scenario& s, int run) {
  return ClampSeedForExport(DeriveSeed(
      e.spec.seed(), absl::StrCat("run/", MethodName(m), "/", shepherd::ScenarioName(s)), run));
}

std::uint64_t EngineSeed(std::uint64_t run_seed) { return engine::EngineSeedForJob(run_seed); }

std::uint64_t AssessmentSeed(const Experiment& e, const shepherd::Scenario& s, int run) {
  return ClampSeedForExport(
      DeriveSeed(e.spec.seed(), absl::StrCat("assess/", shepherd::ScenarioName(s)), run));
}

std::vector<PlannedRun> Plan(const Experiment& e) {
  std::vector<PlannedRun> plan;
  for (int run = 1; run <= e.runs; ++run) {
    for (const shepherd::Scenario& s : e.scenarios) {
      for (Method m : e.methods) {
        PlannedRun p{m, s, run, IsAutomatic(m) ? DesignRunSeed(e, m, s, run) : 0,
                     AssessmentSeed(e, s, run)};
        plan.push_back(p);
      }
    }
  }
  return plan;
}

proto::JobSpec JobSpecFor(const Experiment& e, const PlannedRun& run) {
  proto::JobSpec job;
  job.set_name(absl::StrCat(e.spec.name(), "/", RunKey(run.method, run.scenario, run.run)));
  job.set_method(run.method == Method::kPistacchio ? proto::METHOD_PISTACCHIO
                                                   : proto::METHOD_EVOCMY);
  job.set_scenario(shepherd::ScenarioName(run.scenario));
  job.set_budget(e.budget);
  job.set_seed(run.run_seed);
  *job.mutable_engine()->mutable_frace() = e.spec.frace();
  *job.mutable_engine()->mutable_evolution() = e.spec.evolution();
  *job.mutable_simulation() = e.spec.simulation();
  return job;
}

proto::EngineConfig EngineConfigFor(const Experiment& e, const PlannedRun& run) {
  return engine::EngineConfigForJob(JobSpecFor(e, run));
}

absl::StatusOr<std::string> FixedDesign(Method m, const shepherd::Scenario& s) {
  if (m == Method::kRWalk) return std::string(control::kRWalkFsmString);
  if (m == Method::kManual) {
    auto design = control::ManualDesignFor(s);
    if (!design.ok()) return design.status();
    return design->fsm_string;
  }
  return absl::InvalidArgumentError(
      absl::StrCat(MethodName(m), " designs by running its engine, it has no fixed design"));
}

std::string RunKey(Method m, const shepherd::Scenario& s, int run) {
  return absl::StrCat(MethodName(m), "-", shepherd::ScenarioName(s), "-", run);
}

}  // namespace shepherd::experiment
