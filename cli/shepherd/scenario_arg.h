// A --scenario argument of the client's commands: one of the paper's nine by name, or a scenario
// file (proto/shepherd/scenario.proto) built into its world.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/common/scenario.h"
#include "shepherd/eval/scenario_world.h"
#include "shepherd/job/scenario_spec.h"

namespace shepherd::cli {

struct ScenarioArg {
  std::string name;                       // the nine's name, or the file's `name`
  std::optional<shepherd::Scenario> paper;  // when `name` is one of the nine
  std::string text;                       // a file's text (empty for a name)
  std::shared_ptr<const eval::ScenarioWorld> world;  // a file's world (null for a name)
};

// Error: InvalidArgument "--scenario: ..." (an unknown name, a missing file, or the file's
// error with its position).
inline absl::StatusOr<ScenarioArg> ResolveScenarioArg(std::string_view arg) {
  auto bad = [](const absl::Status& s) {
    return absl::InvalidArgumentError("--scenario: " + std::string(s.message()));
  };
  ScenarioArg out;
  if (!IsScenarioPath(arg)) {
    auto scenario = shepherd::ParseScenario(arg);
    if (!scenario.ok()) return bad(scenario.status());
    out.name = shepherd::ScenarioName(*scenario);
    out.paper = *scenario;
    return out;
  }
  auto source = ReadScenarioArg(arg);
  if (!source.ok()) return bad(source.status());
  auto world = eval::LoadScenarioWorld(source->text, source->origin, {});
  if (!world.ok()) return bad(world.status());
  out.name = source->name;
  out.paper = (*world)->paper;
  out.text = std::move(source->text);
  out.world = *std::move(world);
  return out;
}

}  // namespace shepherd::cli
