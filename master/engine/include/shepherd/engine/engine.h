// The design engines' common interface: an optimizer that asks for evaluations and learns from
// their results, knowing nothing of threads, sockets or processes (the master's scheduler, the
// local evaluator and `shepherd tune` all drive engines through this interface).
//
// Contract:
// - TakeReadyTasks() returns tasks that are ready to run and have not been returned before by
//   this object, in task order, possibly only some of them (EvoCMY: at most 1 024 a call, so
//   that one call is a bounded piece of work); callers call it again after results, and an
//   empty return means every ready task was handed out. Results may come back in any order; the engine moves on (next race step,
//   next generation) only when every task it waits for has a result, so the order of arrival
//   never changes what it does.
// - All randomness comes from the engine's own generator, part of its state.
// - SaveState() may be called after any AddResult(). An engine restored from that state
//   behaves exactly as the saved one would have: its first TakeReadyTasks() calls return every task
//   that was handed out but had no result at the time of the save (so a restarted master
//   re-dispatches them), with the same ids and seeds.
// - Budget: the total number of tasks ever created never exceeds the configured budget.
// Not thread-safe: one thread drives an engine.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/engine.pb.h"

namespace shepherd::engine {

// One simulation (or target-runner call) to perform.
struct EvaluationTask {
  std::uint64_t id = 0;         // unique within the engine, increasing
  std::uint64_t candidate = 0;  // the configuration / individual being evaluated
  std::string controller;       // FSM string, EvoCMY genome line, or a target runner's switches
  int instance_index = 0;       // which instance (row of the race, or seed slot of a generation)
  int instance_position = 0;    // where `instance` is in EngineConfig.instances (0-based); a
                                // target runner gets it + 1 as irace's instance id
  std::string instance;         // the instance itself: a scenario name or a line of an instances file
  std::uint64_t seed = 0;       // the evaluation's seed, chosen by the engine, recorded with it
};

struct EvaluationResult {
  std::uint64_t task_id = 0;
  double cost = 0.0;   // what the engine minimizes
  double score = 0.0;  // the mission's score, recorded and reported, not optimized
  double time = -1.0;  // seconds the evaluation reported (irace's time), < 0: none; not used
};

struct Design {
  std::uint64_t candidate = 0;
  std::string controller;  // FSM string or EvoCMY genome line
  double estimated_cost = 0.0;  // mean cost over the evaluations the engine made of it
  int evaluations = 0;
};

struct Progress {
  std::int64_t budget = 0;         // simulations allowed
  std::int64_t budget_used = 0;    // tasks created so far
  std::int64_t results = 0;        // results received
  int iteration = 0;               // race iteration or generation
  std::optional<Design> best;      // best so far, once there is one
};

class Engine {
 public:
  virtual ~Engine() = default;

  virtual std::vector<EvaluationTask> TakeReadyTasks() = 0;
  // Unknown task id or a second result for a task: FailedPrecondition, nothing changes
  // (callers treat it as a duplicate and drop it). A non-finite cost: InvalidArgument.
  virtual absl::Status AddResult(const EvaluationResult& result) = 0;
  virtual bool Done() const = 0;
  virtual Progress GetProgress() const = 0;
  // The final design once Done(); before that, the best so far (if any).
  virtual std::optional<Design> BestDesign() const = 0;
  virtual proto::EngineState SaveState() const = 0;
};

// The largest budget an engine accepts: 10^9 evaluations, four orders of magnitude above the
// paper's 10^5 a run, so that no budget makes an engine grow without bound.
inline constexpr std::int64_t kMaxBudget = 1'000'000'000;

// The one budget rule, for every way of asking for a budget (a job's budget and engine.budget,
// `shepherd design --budget`, `shepherd tune --budget`, an experiment's budgets, a saved
// state): OK when `budget` is in [1, kMaxBudget], else InvalidArgument naming `field`
// ("budget: must be > 0, got 0", "budget: must be at most 1000000000, got 1000000001").
absl::Status CheckBudget(std::int64_t budget, std::string_view field = "budget");

// The most evaluations one step of the engine of `config` asks for at once, from the engines'
// own defaults for the fields left unset: a generation (EvoCMY: population x
// seeds_per_generation, 100 x 10 by default), or the first race's first test (F-race:
// max_configurations x first_test, 1024 x 5 by default); never more than the budget.
std::int64_t EvaluationsPerStep(const proto::EngineConfig& config);

// A new engine for `config` (see engine.proto). Error: an invalid configuration, named.
absl::StatusOr<std::unique_ptr<Engine>> CreateEngine(const proto::EngineConfig& config);
// OK when CreateEngine(config) would succeed, else its error: the same checks, by making the
// engine and dropping it (so the rules are written once, in the engines).
absl::Status ValidateEngineConfig(const proto::EngineConfig& config);
// An engine that continues from a saved state. Error: a corrupt or inconsistent state.
absl::StatusOr<std::unique_ptr<Engine>> RestoreEngine(const proto::EngineState& state);

}  // namespace shepherd::engine
