#include "shepherd/common/scenario.h"

#include <array>
#include <string>

namespace shepherd {
namespace {

constexpr std::array<Mission, 3> kMissions = {Mission::kAggregation, Mission::kDispersion,
                                              Mission::kHerding};
constexpr std::array<SheepKind, 3> kSheepKinds = {SheepKind::kAttraction, SheepKind::kRepulsion,
                                                  SheepKind::kAttractionRepulsion};

}  // namespace

std::string_view MissionName(Mission m) {
  switch (m) {
    case Mission::kAggregation: return "aggregation";
    case Mission::kDispersion: return "dispersion";
    case Mission::kHerding: return "herding";
  }
  return "?";
}

std::string_view SheepKindName(SheepKind s) {
  switch (s) {
    case SheepKind::kAttraction: return "c1";
    case SheepKind::kRepulsion: return "c2";
    case SheepKind::kAttractionRepulsion: return "c3";
  }
  return "?";
}

std::string ScenarioName(const Scenario& s) {
  return std::string(MissionName(s.mission)) + "-" + std::string(SheepKindName(s.sheep));
}

absl::StatusOr<Mission> ParseMission(std::string_view name) {
  for (Mission m : kMissions) {
    if (MissionName(m) == name) return m;
  }
  return absl::InvalidArgumentError("unknown mission '" + std::string(name) +
                                    "' (aggregation, dispersion, herding)");
}

absl::StatusOr<SheepKind> ParseSheepKind(std::string_view name) {
  for (SheepKind s : kSheepKinds) {
    if (SheepKindName(s) == name) return s;
  }
  return absl::InvalidArgumentError("unknown sheep controller '" + std::string(name) +
                                    "' (c1, c2, c3)");
}

absl::StatusOr<Scenario> ParseScenario(std::string_view name) {
  const auto dash = name.rfind('-');
  if (dash == std::string_view::npos) {
    return absl::InvalidArgumentError("scenario '" + std::string(name) +
                                      "' is not MISSION-SHEEP, e.g. herding-c2");
  }
  auto mission = ParseMission(name.substr(0, dash));
  if (!mission.ok()) return mission.status();
  auto sheep = ParseSheepKind(name.substr(dash + 1));
  if (!sheep.ok()) return sheep.status();
  return Scenario{*mission, *sheep};
}

std::vector<Scenario> AllScenarios() {
  std::vector<Scenario> all;
  for (Mission m : kMissions) {
    for (SheepKind s : kSheepKinds) all.push_back({m, s});
  }
  return all;
}

}  // namespace shepherd
