// EvoCMY's evolution (SPEC 5): a generational algorithm with elitism over 192 weights.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "absl/strings/str_cat.h"
#include "engine_internal.h"
#include "shepherd/common/genome_text.h"
#include "shepherd/common/rng.h"

namespace shepherd::engine {
namespace {

// The defaults of a job that leaves them unset (SPEC: the paper's EvoCMY).
constexpr int kDefaultPopulation = 100;
constexpr int kDefaultElites = 20;
constexpr int kDefaultSeedsPerGeneration = 10;
constexpr int kMaxPopulation = 2000;  // breeding a generation stays well under 50 ms (docs/service.md)
constexpr int kMaxSeedsPerGeneration = 1000;
constexpr std::int64_t kMaxGenerationTasks = 100000;
// Tasks a TakeReadyTasks hands out at most (docs/service.md, "Work per request").
constexpr size_t kTasksAtOnce = 1024;
constexpr int kGenomeSize = kEvoWeights;  // 8 outputs x 24 inputs (common/genome_text.h)
constexpr double kWeightLimit = kEvoWeightBound;
// The mutation treats the last 20% of the genome differently; 20% of 192 is 38.4 weights,
// we take the last 38 (indexes 154..191).
constexpr int kTailStart = kGenomeSize - kGenomeSize / 5;

int PopulationOf(const proto::EvolutionOptions& ev) {
  return ev.population() > 0 ? ev.population() : kDefaultPopulation;
}
int SeedsPerGenerationOf(const proto::EvolutionOptions& ev) {
  return ev.seeds_per_generation() > 0 ? ev.seeds_per_generation() : kDefaultSeedsPerGeneration;
}

// The genome line of a stored individual (common/genome_text.h).
std::string GenomeLine(const google::protobuf::RepeatedField<double>& weights) {
  return PrintGenome(std::span<const double>(weights.data(), weights.size()));
}

class EvolutionEngine : public Engine {
 public:
  explicit EvolutionEngine(const proto::EngineConfig& config) : config_(config) {}

  absl::Status Init() {
    const auto& ev = config_.evolution();
    population_size_ = PopulationOf(ev);
    elites_ = ev.elites() > 0 ? ev.elites() : kDefaultElites;
    seeds_per_generation_ = SeedsPerGenerationOf(ev);
    if (ev.population() < 0 || ev.elites() < 0 || ev.seeds_per_generation() < 0) {
      return absl::InvalidArgumentError("evolution: population, elites and seeds_per_generation must be >= 0");
    }
    // Bounds on one generation (what is held and handed out at once): 100 times the paper's
    // 100 x 10.
    if (population_size_ > kMaxPopulation || seeds_per_generation_ > kMaxSeedsPerGeneration ||
        std::int64_t{population_size_} * seeds_per_generation_ > kMaxGenerationTasks) {
      return absl::InvalidArgumentError(absl::StrCat(
          "evolution: population must be at most ", kMaxPopulation, ", seeds_per_generation at most ",
          kMaxSeedsPerGeneration, " and their product at most ", kMaxGenerationTasks, ", got ",
          population_size_, " x ", seeds_per_generation_));
    }
    if (elites_ >= population_size_) {
      return absl::InvalidArgumentError("evolution.elites must be smaller than evolution.population");
    }
    if (config_.instances_size() == 0) {
      return absl::InvalidArgumentError("instances: EvoCMY needs at least one scenario");
    }
    const std::int64_t per_generation = std::int64_t{population_size_} * seeds_per_generation_;
    if (config_.budget() < per_generation) {
      return absl::InvalidArgumentError(absl::StrCat(
          "budget: ", config_.budget(), " is less than one generation (", per_generation, ")"));
    }
    return absl::OkStatus();
  }

  void Start() {
    state_.set_generations_total(
        static_cast<int>(config_.budget() / (std::int64_t{population_size_} * seeds_per_generation_)));
    Rng rng(config_.seed());
    for (int i = 0; i < population_size_; ++i) {
      proto::EvolutionState::Individual* ind = state_.add_population();
      ind->set_id(state_.next_candidate_id());
      state_.set_next_candidate_id(state_.next_candidate_id() + 1);
      for (int w = 0; w < kGenomeSize; ++w) ind->add_weights(rng.Uniform(-1.0, 1.0));
    }
    SaveRng(rng);
    StartGeneration();
  }

  absl::Status LoadState(const proto::EngineState& state) {
    if (!state_.ParseFromString(state.engine_data())) {
      return absl::DataLossError("engine state: cannot parse EvolutionState");
    }
    if (state_.rng_state_size() != 4 || state_.population_size() != population_size_ ||
        state_.tasks_size() > population_size_ * seeds_per_generation_) {
      return absl::DataLossError("engine state: inconsistent EvolutionState");
    }
    for (const auto& ind : state_.population()) {
      if (ind.weights_size() != kGenomeSize) return absl::DataLossError("engine state: genome size");
    }
    // Tasks handed out without a result are handed out again by the next TakeReadyTasks.
    for (auto& task : *state_.mutable_tasks()) {
      if (!task.has_result()) task.set_handed_out(false);
    }
    scan_ = 0;
    generation_results_ = static_cast<int>(std::count_if(
        state_.tasks().begin(), state_.tasks().end(), [](const auto& t) { return t.has_result(); }));
    return absl::OkStatus();
  }

  std::vector<EvaluationTask> TakeReadyTasks() override {
    // At most kTasksAtOnce a call, in task order (a large generation is handed out over
    // several calls: each formats at most that many genomes, a bounded piece of the loop).
    std::vector<EvaluationTask> out;
    auto& tasks = *state_.mutable_tasks();
    for (; scan_ < static_cast<size_t>(tasks.size()) && out.size() < kTasksAtOnce; ++scan_) {
      auto& task = tasks[static_cast<int>(scan_)];
      if (task.handed_out()) continue;
      task.set_handed_out(true);
      out.push_back(MakeTask(task));
    }
    return out;
  }

  absl::Status AddResult(const EvaluationResult& result) override {
    if (!std::isfinite(result.cost)) {
      return absl::InvalidArgumentError(absl::StrCat("cost of task ", result.task_id, " is not finite"));
    }
    proto::EvolutionState::Task* task = FindTask(result.task_id);
    if (task == nullptr || task->has_result() || !task->handed_out()) {
      return absl::FailedPreconditionError(
          absl::StrCat("task ", result.task_id, ": unknown, not handed out, or already has a result"));
    }
    task->set_has_result(true);
    task->set_cost(result.cost);
    state_.set_results_received(state_.results_received() + 1);
    if (++generation_results_ == state_.tasks_size()) {
      EndGeneration();
    }
    return absl::OkStatus();
  }

  bool Done() const override { return state_.done(); }

  Progress GetProgress() const override {
    Progress p;
    p.budget = config_.budget();
    p.budget_used = state_.tasks_created();
    p.results = state_.results_received();
    p.iteration = state_.generation();
    p.best = BestDesign();
    return p;
  }

  std::optional<Design> BestDesign() const override {
    if (!state_.has_best()) return std::nullopt;
    const auto& best = state_.best();
    Design d;
    d.candidate = best.id();
    d.controller = GenomeLine(best.weights());
    d.evaluations = best.total_evaluations();
    d.estimated_cost = best.total_evaluations() > 0 ? best.total_cost_sum() / best.total_evaluations() : 0.0;
    return d;
  }

  proto::EngineState SaveState() const override {
    proto::EngineState s;
    s.set_format_version(kStateFormatVersion);
    *s.mutable_config() = config_;
    state_.SerializeToString(s.mutable_engine_data());
    return s;
  }

 private:
  Rng LoadRng() const {
    Rng::State st;
    for (int i = 0; i < 4; ++i) st[i] = state_.rng_state(i);
    return Rng::FromState(st);
  }
  void SaveRng(const Rng& rng) {
    state_.clear_rng_state();
    for (std::uint64_t w : rng.state()) state_.add_rng_state(w);
  }

  proto::EvolutionState::Task* FindTask(std::uint64_t id) {
    // Task ids of a generation are consecutive.
    if (state_.tasks_size() == 0) return nullptr;
    const std::uint64_t first = state_.tasks(0).id();
    if (id < first || id - first >= static_cast<std::uint64_t>(state_.tasks_size())) return nullptr;
    return state_.mutable_tasks(static_cast<int>(id - first));
  }

  EvaluationTask MakeTask(const proto::EvolutionState::Task& task) const {
    const auto& ind = state_.population(task.individual());
    EvaluationTask t;
    t.id = task.id();
    t.candidate = ind.id();
    // Each individual is evaluated on every seed of the generation: format its genome once.
    auto cached = genome_cache_.find(ind.id());
    if (cached == genome_cache_.end()) {
      cached = genome_cache_.emplace(ind.id(), GenomeLine(ind.weights())).first;
    }
    t.controller = cached->second;
    t.instance_index = task.slot();
    t.instance_position = task.slot() % config_.instances_size();
    t.instance = config_.instances(t.instance_position);
    t.seed = state_.seeds(task.slot());
    return t;
  }

  void StartGeneration() {
    // The elites carry over with their ids and genomes: their lines stay formatted (a fifth of
    // the formatting, which is most of the engine's work); the others' are dropped.
    std::unordered_set<std::uint64_t> alive;
    for (const auto& ind : state_.population()) alive.insert(ind.id());
    std::erase_if(genome_cache_, [&](const auto& entry) { return !alive.count(entry.first); });
    Rng rng = LoadRng();
    state_.set_generation(state_.generation() + 1);
    state_.clear_seeds();
    for (int s = 0; s < seeds_per_generation_; ++s) {
      state_.add_seeds(static_cast<std::uint64_t>(rng.UniformInt(0, (std::int64_t{1} << 31) - 1)));
    }
    SaveRng(rng);
    state_.clear_tasks();
    scan_ = 0;
    generation_results_ = 0;
    for (auto& ind : *state_.mutable_population()) {
      ind.set_generation_cost_sum(0.0);
      ind.set_generation_evaluations(0);
    }
    for (int i = 0; i < population_size_; ++i) {
      for (int s = 0; s < seeds_per_generation_; ++s) {
        auto* task = state_.add_tasks();
        task->set_id(state_.next_task_id());
        state_.set_next_task_id(state_.next_task_id() + 1);
        task->set_individual(i);
        task->set_slot(s);
      }
    }
    state_.set_tasks_created(state_.tasks_created() + population_size_ * seeds_per_generation_);
  }

  void EndGeneration() {
    // Fitness = mean of -cost over the generation's seeds: sort by mean cost, ties by position.
    // Sums in task order, so that the order in which results arrived changes nothing.
    for (const auto& task : state_.tasks()) {
      auto* ind = state_.mutable_population(task.individual());
      ind->set_generation_cost_sum(ind->generation_cost_sum() + task.cost());
      ind->set_generation_evaluations(ind->generation_evaluations() + 1);
      ind->set_total_cost_sum(ind->total_cost_sum() + task.cost());
      ind->set_total_evaluations(ind->total_evaluations() + 1);
    }
    const int n = population_size_;
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> mean(n);
    for (int i = 0; i < n; ++i) {
      const auto& ind = state_.population(i);
      mean[i] = ind.generation_cost_sum() / ind.generation_evaluations();
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return mean[a] < mean[b]; });
    *state_.mutable_best() = state_.population(order[0]);
    if (state_.generation() >= state_.generations_total()) {
      state_.clear_tasks();
      state_.set_done(true);
      return;
    }
    Rng rng = LoadRng();
    google::protobuf::RepeatedPtrField<proto::EvolutionState::Individual> next;
    for (int e = 0; e < elites_; ++e) *next.Add() = state_.population(order[e]);
    for (int o = elites_; o < n; ++o) {
      const int parent = order[rng.UniformInt(0, elites_ - 1)];
      proto::EvolutionState::Individual* child = next.Add();
      child->set_id(state_.next_candidate_id());
      state_.set_next_candidate_id(state_.next_candidate_id() + 1);
      const auto& pw = state_.population(parent).weights();
      const bool severe = rng.Bernoulli(0.5);
      for (int w = 0; w < kGenomeSize; ++w) {
        const double delta = rng.Uniform(-1.0, 1.0);
        const double u = rng.Uniform();
        double value = pw[w];
        double add = 0.7, replace = 0.2;  // the rest: unchanged
        if (!severe) {
          if (w < kTailStart) {
            add = 1.0;
            replace = 0.0;
          } else {
            add = 0.5;
            replace = 0.2;
          }
        }
        if (u < add) {
          value += delta;
        } else if (u < add + replace) {
          value = delta;
        }
        child->add_weights(std::clamp(value, -kWeightLimit, kWeightLimit));
      }
    }
    for (auto& ind : next) {
      ind.set_generation_cost_sum(0.0);
      ind.set_generation_evaluations(0);
    }
    state_.mutable_population()->Swap(&next);
    SaveRng(rng);
    StartGeneration();
  }

  proto::EngineConfig config_;
  int population_size_ = kDefaultPopulation, elites_ = kDefaultElites,
      seeds_per_generation_ = kDefaultSeedsPerGeneration;
  proto::EvolutionState state_;
  // Genome lines of the current population by individual id; derived from state_, not saved.
  mutable std::unordered_map<std::uint64_t, std::string> genome_cache_;
  size_t scan_ = 0;  // tasks before it were handed out (TakeReadyTasks resumes there)
  // Tasks of the current generation with a result (derived from state_, not saved): the
  // generation ends when it reaches tasks_size(), without scanning the tasks on every result.
  int generation_results_ = 0;
};

}  // namespace

std::int64_t EvolutionEvaluationsPerStep(const proto::EngineConfig& config) {
  return std::int64_t{PopulationOf(config.evolution())} * SeedsPerGenerationOf(config.evolution());
}

absl::StatusOr<std::unique_ptr<Engine>> CreateEvolutionEngine(const proto::EngineConfig& config) {
  auto engine = std::make_unique<EvolutionEngine>(config);
  if (absl::Status s = engine->Init(); !s.ok()) return s;
  engine->Start();
  return engine;
}

absl::StatusOr<std::unique_ptr<Engine>> RestoreEvolutionEngine(const proto::EngineState& state) {
  auto engine = std::make_unique<EvolutionEngine>(state.config());
  if (absl::Status s = engine->Init(); !s.ok()) return s;
  if (absl::Status s = engine->LoadState(state); !s.ok()) return s;
  return engine;
}

}  // namespace shepherd::engine
