// Read-only views of an Iterated F-race engine, for tests, progress displays and docs.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "shepherd/engine/engine.h"

namespace shepherd::engine {

struct RaceSnapshot {
  int iteration = 0;        // 1-based
  int planned_iterations = 0;
  int min_survivors = 0;
  int step = 0;             // 1-based step of the race (irace's current.task); 0 before the first
  std::vector<std::uint64_t> members;  // configurations in the race, elites first
  std::vector<bool> alive;
  std::vector<int> protected_steps;    // elites: stored results not yet reached (>0: cannot be dropped)
  std::vector<std::uint64_t> elites;   // elites of the last finished race, best first
  int soft_restarts = 0;
  std::int64_t planned_rows = 0;       // instance rows planned so far (each with its seed)
};

// The state of the race an Iterated F-race engine is running; nullopt for other engines.
std::optional<RaceSnapshot> InspectRace(const Engine& engine);

// Pistacchio's design space as compiled into the library (configs/pistacchio/parameters.txt);
// empty if the file did not exist at build time.
std::string_view PistacchioSpaceText();

}  // namespace shepherd::engine
