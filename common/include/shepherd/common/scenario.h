// Missions and sheep kinds, and their names on command lines and in files.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd {

enum class Mission { kAggregation, kDispersion, kHerding };

// The sheep's fixed control software (SPEC 3): C1 attraction, C2 repulsion, C3 both.
enum class SheepKind { kAttraction, kRepulsion, kAttractionRepulsion };

// A scenario is a mission with a sheep controller: 3 x 3 = 9 of them.
struct Scenario {
  Mission mission = Mission::kAggregation;
  SheepKind sheep = SheepKind::kAttraction;
  friend bool operator==(const Scenario&, const Scenario&) = default;
};

std::string_view MissionName(Mission m);    // "aggregation", "dispersion", "herding"
std::string_view SheepKindName(SheepKind s);  // "c1", "c2", "c3"
std::string ScenarioName(const Scenario& s);  // e.g. "herding-c2"

absl::StatusOr<Mission> ParseMission(std::string_view name);
absl::StatusOr<SheepKind> ParseSheepKind(std::string_view name);
// "MISSION-SHEEP", e.g. "herding-c2". Error names the bad part and lists the valid ones.
absl::StatusOr<Scenario> ParseScenario(std::string_view name);

// All nine, missions in the paper's order (aggregation, dispersion, herding), then sheep.
std::vector<Scenario> AllScenarios();

}  // namespace shepherd
