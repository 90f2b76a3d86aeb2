#include "shepherd/job/job_spec.h"

#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/scenario.h"
#include "shepherd/common/simulation_settings.h"
#include "shepherd/common/start_disc.h"
#include "shepherd/job/scenario_spec.h"
#include "shepherd/job/settings_proto.h"
#include "shepherd/job/text_format.h"
#include "shepherd/job/utf8_fields.h"

namespace shepherd {

absl::StatusOr<proto::JobSpec> ParseJobSpec(std::string_view text, std::string_view source_name) {
  proto::JobSpec spec;
  if (absl::Status parsed = ParseTextFormat(text, source_name, spec); !parsed.ok()) return parsed;
  absl::Status valid = ValidateJobSpec(spec);
  if (!valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(std::string(source_name), ": ", valid.message()));
  }
  return spec;
}

absl::StatusOr<proto::JobSpec> LoadJobSpecFile(const std::string& path) {
  auto text = ReadBoundedFile(path, "job file");
  if (!text.ok()) return text.status();
  proto::JobSpec spec;
  if (absl::Status parsed = ParseTextFormat(*text, path, spec); !parsed.ok()) return parsed;
  if (IsScenarioPath(spec.scenario()) && spec.scenario_text().empty()) {
    // A scenario file, relative to the job file's folder.
    const std::filesystem::path scenario(spec.scenario());
    const std::filesystem::path file =
        scenario.is_absolute() ? scenario : std::filesystem::path(path).parent_path() / scenario;
    auto read = ReadBoundedFile(file.string(), "scenario file", kMaxScenarioTextBytes);
    if (!read.ok()) return absl::Status(read.status().code(), absl::StrCat(path, ": scenario: ", read.status().message()));
    auto resolved = ResolveScenario(*read, file.string(), spec.simulation());
    if (!resolved.ok()) return resolved.status();
    spec.set_scenario(resolved->spec.name());
    spec.set_scenario_text(*std::move(read));
  }
  absl::Status valid = ValidateJobSpec(spec);
  if (!valid.ok()) return absl::InvalidArgumentError(absl::StrCat(path, ": ", valid.message()));
  return spec;
}

namespace {

// A job whose scenario is a file's text: the scenario's rules with the job's settings, one
// instance (the scenario), its name in `scenario`.
absl::Status ValidateScenarioFileJob(const proto::JobSpec& spec) {
  if (!spec.engine().instances().empty()) {
    return absl::InvalidArgumentError(
        "engine.instances: a job with a scenario file runs on that scenario only (leave it unset)");
  }
  auto resolved = ResolveScenario(spec.scenario_text(), "scenario_text", spec.simulation());
  if (!resolved.ok()) return resolved.status();
  if (spec.scenario() != resolved->spec.name()) {
    return absl::InvalidArgumentError(absl::StrCat("scenario: must be the scenario file's name '",
                                                   resolved->spec.name(), "', got '", spec.scenario(), "'"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateJobSpec(const proto::JobSpec& spec, EvaluatedBy evaluated_by) {
  const bool simulated = evaluated_by == EvaluatedBy::kSimulator;
  if (simulated) {
    if (absl::Status utf8 = ValidateUtf8Fields(spec); !utf8.ok()) return utf8;
  }
  if (spec.method() == proto::METHOD_UNSPECIFIED) {
    return absl::InvalidArgumentError(
        "method: missing (METHOD_PISTACCHIO, METHOD_EVOCMY or METHOD_IRACE)");
  }
  const proto::EngineConfig& engine = spec.engine();
  if (engine.method() != proto::METHOD_UNSPECIFIED && engine.method() != spec.method()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "engine.method: ", proto::Method_Name(engine.method()), " contradicts method ",
        proto::Method_Name(spec.method()), " (leave it unset)"));
  }
  if (spec.scenario().empty() && engine.instances().empty()) {
    return absl::InvalidArgumentError("scenario: missing (e.g. \"herding-c2\")");
  }
  if (!spec.scenario_text().empty()) return ValidateScenarioFileJob(spec);
  if (IsScenarioPath(spec.scenario())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "scenario: '", spec.scenario(),
        "' is a file: a job carries its text in scenario_text (shepherd submit and run read it)"));
  }
  if (!spec.scenario().empty()) {
    auto scenario = shepherd::ParseScenario(spec.scenario());
    if (!scenario.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("scenario: ", scenario.status().message()));
    }
  }
  for (int i = 0; simulated && i < engine.instances_size(); ++i) {
    auto scenario = shepherd::ParseScenario(engine.instances(i));
    if (!scenario.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("engine.instances[", i, "]: ", scenario.status().message()));
    }
  }
  const SimulationSettings settings = SimulationSettingsFromProto(spec.simulation());
  if (absl::Status s = ValidateSimulationSettings(settings); !s.ok()) return s;
  // The robots must fit the start disc of every scenario the job evaluates on.
  std::vector<std::string> scenarios;
  if (simulated) scenarios.assign(engine.instances().begin(), engine.instances().end());
  if (!spec.scenario().empty()) scenarios.insert(scenarios.begin(), spec.scenario());
  for (const std::string& name : scenarios) {
    const Mission mission = ParseScenario(name)->mission;  // parsed above
    absl::Status fits = CheckRobotsFitStartDisc(settings.shepherds + settings.sheep, StartDiscRadius(mission));
    if (!fits.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("simulation: shepherds + sheep: ", fits.message(), " of ", name));
    }
  }
  return absl::OkStatus();
}

}  // namespace shepherd
