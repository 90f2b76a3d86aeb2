// The one seed-derivation scheme of Shepherd.
//
// Every seed used anywhere descends from a seed the user gave (a job's or an experiment's) by
// DeriveSeed, so that a run can be repeated exactly and every seed can be recorded. Children
// of one parent with different (purpose, index) are independent for all practical purposes.
//
//   experiment seed -> design run r of m on s  DeriveSeed(experiment, "run/<m>/<s>", r)
//                   -> assessment r on s       DeriveSeed(experiment, "assess/<s>", r)
//   job seed        -> engine generator        DeriveSeed(job, "engine", 0), unless the job's
//                                              engine config sets its own seed
//   design run seed -> engine generator        DeriveSeed(run, "engine", 0) (as a job's)
//   engine          -> evaluation seeds        drawn from the engine's own Rng (recorded per
//                                              task; below 2^31 in the design engines)
//   episode seed    -> placement               DeriveSeed(episode, "placement", 0)
//                   -> robot i noise           DeriveSeed(episode, "noise", i)
//                   -> robot i controller      DeriveSeed(episode, "controller", i)
#pragma once

#include <cstdint>
#include <string_view>

namespace shepherd {

// A child seed of `parent` for `purpose` (a short constant name) and `index`, below 2^53 (so it
// is its own ClampSeedForExport). Pure function.
std::uint64_t DeriveSeed(std::uint64_t parent, std::string_view purpose, std::uint64_t index);

// Seeds shown to users and passed on command lines are kept below 2^53 so that they survive
// JSON and R (irace) round trips exactly: the low 53 bits of `seed` (a mask, not a clamp to
// 2^53 - 1). Commands that take a seed compare it with this to refuse one not below 2^53.
std::uint64_t ClampSeedForExport(std::uint64_t seed);

}  // namespace shepherd
