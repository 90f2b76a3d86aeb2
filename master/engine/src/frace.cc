// Iterated F-race (SPEC 6; irace 3.5's irace_run with its defaults: elitist, soft restart):
// the iterations, each one race (race.h) among the elites and newly sampled configurations.
//
// The engine is a state machine: Advance() runs the algorithm until it needs evaluations (one
// race step: every alive configuration lacking a result on the step's instance) and then
// waits for all of them. Everything it does is a function of its configuration and of the
// results, never of their order of arrival, so its checkpoint is the list of results and
// RestoreFRaceEngine replays it (see engine.proto, FRaceState).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/strings/str_cat.h"
#include "google/protobuf/arena.h"
#include "engine_internal.h"
#include "frace_plan.h"
#include "race.h"
#include "shepherd/irace/forbidden.h"
#include "shepherd/irace/parameter_space.h"
#include "shepherd/common/pistacchio_space.h"
#include "shepherd/common/rng.h"
#include "shepherd/engine/frace.h"
#include "shepherd/engine/sampling.h"

namespace shepherd::engine {

namespace {

struct PendingTask {
  std::uint64_t id = 0;
  int member = 0;  // position in the race
  bool has_result = false;
  double cost = 0.0;
};

class FRaceEngine : public Engine {
 public:
  FRaceEngine(proto::EngineConfig config, ParameterSpace space)
      : config_(std::move(config)), space_(std::move(space)), rng_(config_.seed()) {}

  absl::Status Init() {
    const auto& f = config_.frace();
    if (f.iterations() < 0 || f.min_survivors() < 0 || f.first_test() < 0 || f.mu() < 0 ||
        f.elitist_new_instances() < 0 || f.max_configurations() < 0 || f.each_test() < 0 ||
        f.digits() < 0 || f.digits() > 15 || f.confidence() < 0 ||
        f.confidence() >= 1 || f.elitist_limit() < 0 || f.nb_configurations() < 0 ||
        !(f.soft_restart_threshold() >= 0 && f.soft_restart_threshold() <= 1)) {
      return absl::InvalidArgumentError(
          "frace: options must be >= 0, digits <= 15, confidence < 1 and soft_restart_threshold <= 1");
    }
    if (config_.instances_size() == 0) return absl::InvalidArgumentError("instances: none given");
    n_param_ = space_.NumFreeParameters();
    if (n_param_ < 1) return absl::InvalidArgumentError("parameter_space: no free parameter");
    const double derived = std::floor(2.0 + std::log2(static_cast<double>(n_param_)));
    options_.iterations = f.iterations();
    options_.min_survivors = f.min_survivors() > 0 ? f.min_survivors() : static_cast<int>(derived);
    if (f.first_test() > 0) options_.first_test = f.first_test();
    if (f.each_test() > 0) options_.each_test = f.each_test();
    if (f.mu() > 0) options_.mu = f.mu();
    if (f.confidence() > 0) options_.confidence = f.confidence();
    if (f.elitist_new_instances() > 0) options_.elitist_new_instances = f.elitist_new_instances();
    if (f.max_configurations() > 0) options_.max_configurations = f.max_configurations();
    int digits = 4;
    for (const Parameter& p : space_.parameters()) {
      if (p.type == ParameterType::kReal) digits = p.digits;
    }
    options_.soft_restart_threshold =
        f.has_soft_restart_threshold() ? f.soft_restart_threshold() : std::pow(10.0, -digits);
    if (f.has_elitist_limit()) options_.elitist_limit = f.elitist_limit();
    if (f.has_soft_restart()) options_.soft_restart = f.soft_restart();
    if (f.has_sample_instances()) options_.sample_instances = f.sample_instances();
    options_.nb_configurations = f.nb_configurations();
    options_.deterministic = f.deterministic();
    if (options_.deterministic && config_.instances_size() < options_.first_test) {
      return absl::InvalidArgumentError(absl::StrCat(
          "deterministic: the number of instances (", config_.instances_size(),
          ") cannot be smaller than first_test (", options_.first_test, "), as in irace"));
    }
    for (int i = 0; i < config_.initial_configurations_size(); ++i) {
      auto c = space_.FromCommandLine(config_.initial_configurations(i));
      absl::Status valid = c.ok() ? space_.Validate(*c) : c.status();
      if (!valid.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat("initial_configurations[", i, "]: ", valid.message()));
      }
      initial_.push_back(std::move(*c));
    }
    std::vector<std::string> forbidden(config_.forbidden().begin(), config_.forbidden().end());
    auto rules = ForbiddenConfigurations::Parse(forbidden, space_);
    if (!rules.ok()) return absl::InvalidArgumentError(absl::StrCat("forbidden: ", rules.status().message()));
    forbidden_ = *std::move(rules);
    for (std::size_t i = 0; i < initial_.size(); ++i) {
      if (const Expression* e = forbidden_.Forbidding(space_, initial_[i])) {
        return absl::InvalidArgumentError(absl::StrCat("initial_configurations[", i,
                                                       "]: forbidden by '", e->text(), "'"));
      }
    }
    nb_iterations_ = f.iterations() > 0 ? f.iterations() : static_cast<int>(derived);
    remaining_budget_ = config_.budget();
    const std::int64_t minimum = MinimumBudget(options_, nb_iterations_);
    if (config_.budget() < minimum) {
      return absl::InvalidArgumentError(absl::StrCat(
          "budget: ", config_.budget(), " is too small for Iterated F-race over ", n_param_,
          " parameters (", nb_iterations_, " iterations, ", options_.min_survivors,
          " survivors): at least ", minimum, " needed"));
    }
    return absl::OkStatus();
  }

  // Error: the first race could not be sampled (every draw forbidden, kForbiddenDraws).
  absl::Status Start() {
    AddInstances(std::min(CeilDiv(config_.budget(), options_.min_survivors), kRowsAtOnce));
    Advance();
    if (all_forbidden_ && candidates_.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "forbidden: ", kForbiddenDraws, " configurations sampled in a row were all forbidden "
          "(irace stops the same way); the expressions leave too little of the space"));
    }
    return absl::OkStatus();
  }

  std::vector<EvaluationTask> TakeReadyTasks() override {
    std::vector<EvaluationTask> out;
    for (PendingTask& t : batch_) {
      if (t.id < next_unhanded_task_id_ || t.has_result) continue;
      out.push_back(MakeTask(t));
    }
    if (!batch_.empty()) next_unhanded_task_id_ = std::max(next_unhanded_task_id_, batch_.back().id + 1);
    return out;
  }

  absl::Status AddResult(const EvaluationResult& result) override {
    if (!std::isfinite(result.cost)) {
      return absl::InvalidArgumentError(absl::StrCat("cost of task ", result.task_id, " is not finite"));
    }
    PendingTask* task = nullptr;
    if (!batch_.empty() && result.task_id >= batch_.front().id && result.task_id <= batch_.back().id) {
      task = &batch_[result.task_id - batch_.front().id];
    }
    if (task == nullptr || task->has_result || task->id >= next_unhanded_task_id_) {
      return absl::FailedPreconditionError(
          absl::StrCat("task ", result.task_id, ": unknown, not handed out, or already has a result"));
    }
    task->has_result = true;
    task->cost = result.cost;
    log_.push_back(result);
    if (++batch_results_ == static_cast<int>(batch_.size())) {
      FinishStep();
      Advance();
    }
    return absl::OkStatus();
  }

  bool Done() const override { return done_; }

  Progress GetProgress() const override {
    Progress p;
    p.budget = config_.budget();
    p.budget_used = tasks_created_;
    p.results = static_cast<std::int64_t>(log_.size());
    p.iteration = iteration_;
    p.best = BestDesign();
    return p;
  }

  std::optional<Design> BestDesign() const override {
    if (elites_.empty()) return std::nullopt;
    const Candidate& c = candidates_[elites_[0] - 1];
    Design d;
    d.candidate = c.id;
    d.controller = c.controller;
    double sum = 0;
    int n = 0;
    for (double x : c.costs) {
      if (!std::isnan(x)) {
        sum += x;
        ++n;
      }
    }
    d.evaluations = n;
    d.estimated_cost = n > 0 ? sum / n : 0.0;
    return d;
  }

  proto::EngineState SaveState() const override {
    proto::EngineState s;
    s.set_format_version(kStateFormatVersion);
    *s.mutable_config() = config_;
    // One message a result: built on an arena (freed at once, not message by message).
    google::protobuf::Arena arena;
    auto& f = *google::protobuf::Arena::CreateMessage<proto::FRaceState>(&arena);
    f.mutable_results()->Reserve(static_cast<int>(log_.size()));
    for (const EvaluationResult& r : log_) {
      auto* out = f.add_results();
      out->set_task_id(r.task_id);
      out->set_cost(r.cost);
      out->set_score(r.score);
    }
    for (std::uint64_t w : rng_.state()) f.add_rng_state(w);
    f.set_tasks_created(tasks_created_);
    f.SerializeToString(s.mutable_engine_data());
    return s;
  }

  RaceSnapshot Snapshot() const {
    RaceSnapshot s;
    s.iteration = iteration_;
    s.planned_iterations = nb_iterations_;
    s.min_survivors = options_.min_survivors;
    s.step = race_.step();
    s.members = race_.members();
    s.alive = race_.alive();
    s.protected_steps = race_.protected_steps();
    s.elites = elites_;
    s.soft_restarts = soft_restarts_;
    s.planned_rows = static_cast<std::int64_t>(instances_.size());
    return s;
  }

  // Replays a saved list of results; see RestoreFRaceEngine.
  absl::Status Replay(const proto::FRaceState& saved) {
    std::map<std::uint64_t, EvaluationResult> by_id;
    for (const auto& r : saved.results()) {
      if (!by_id.emplace(r.task_id(), EvaluationResult{r.task_id(), r.cost(), r.score()}).second) {
        return absl::DataLossError(absl::StrCat("engine state: two results for task ", r.task_id()));
      }
    }
    size_t used = 0;
    for (;;) {
      const std::vector<EvaluationTask> tasks = TakeReadyTasks();
      bool fed = false;
      for (const EvaluationTask& t : tasks) {
        auto it = by_id.find(t.id);
        if (it == by_id.end()) continue;
        if (absl::Status s = AddResult(it->second); !s.ok()) {
          return absl::DataLossError(absl::StrCat("engine state: replay failed: ", s.message()));
        }
        fed = true;
        ++used;
      }
      if (!fed) break;
    }
    if (used != by_id.size()) {
      return absl::DataLossError("engine state: results for tasks the engine never created");
    }
    Rng::State expected;
    if (saved.rng_state_size() != 4) return absl::DataLossError("engine state: rng_state");
    for (int i = 0; i < 4; ++i) expected[i] = saved.rng_state(i);
    if (expected != rng_.state() || saved.tasks_created() != tasks_created_) {
      return absl::DataLossError(
          "engine state: replay does not reproduce the saved generator state (different engine version or corrupt state)");
    }
    // Keep the original arrival order in the log, and hand out again every open task.
    log_.clear();
    for (const auto& r : saved.results()) log_.push_back({r.task_id(), r.cost(), r.score()});
    next_unhanded_task_id_ = batch_.empty() ? next_task_id_ : batch_.front().id;
    return absl::OkStatus();
  }

 private:
  // irace plans ceil(budget / minSurv) instance rows; at most this many are planned at once
  // (a race that reaches the end of them ends there), and rows are added again when fewer
  // than half of them are left unseen. Below 2^17 planned rows (every budget up to
  // 131 072 x minSurv) this is irace's plan exactly; above, it bounds the time and memory of
  // building and advancing the engine whatever the budget.
  static constexpr std::int64_t kRowsAtOnce = std::int64_t{1} << 18;

  // irace's generateInstances (frace_plan.h); deterministic: the instances once, never more.
  void AddInstances(std::int64_t n) {
    if (options_.deterministic && !instances_.empty()) return;
    AddInstanceRows(config_.instances_size(), n, options_.sample_instances, options_.deterministic,
                    rng_, instances_);
  }

  EvaluationTask MakeTask(const PendingTask& t) const {
    const Candidate& c = candidates_[race_.members()[t.member] - 1];
    const int row = race_.current_row();
    EvaluationTask out;
    out.id = t.id;
    out.candidate = c.id;
    out.controller = c.controller;
    out.instance_index = row;
    out.instance_position = instances_[row].instance;
    out.instance = config_.instances(instances_[row].instance);
    out.seed = instances_[row].seed;
    return out;
  }

  std::uint64_t AddCandidate(Configuration config, std::uint64_t parent) {
    Candidate c;
    c.id = candidates_.size() + 1;
    c.config = std::move(config);
    c.controller = space_.ToCommandLine(c.config);
    c.parent = parent;
    candidates_.push_back(std::move(c));
    return candidates_.back().id;
  }

  Candidate& Get(std::uint64_t id) { return candidates_[id - 1]; }

  // ---- Iterations (irace_run) ----

  void Advance() {
    while (!done_ && batch_.empty()) {
      if (!in_race_) {
        if (!StartIteration()) {
          --iteration_;  // the iteration that was not started
          done_ = true;
          return;
        }
      }
      NextStep();
    }
  }

  // Plans and samples the next iteration; false when Iterated F-race stops.
  bool StartIteration() {
    const std::int64_t n_elites = static_cast<std::int64_t>(elites_.size());
    std::int64_t budget = 0, n_conf = 0;
    for (;;) {
      ++iteration_;
      if (remaining_budget_ <= 0) return false;
      if (iteration_ > nb_iterations_) {
        if (options_.iterations != 0) return false;
        nb_iterations_ = iteration_;
      }
      budget = remaining_budget_ / (nb_iterations_ - iteration_ + 1);
      n_conf = first_race_ ? NbConfigurations(options_, budget, iteration_, 0, 0, 0)
                           : NbConfigurations(options_, budget, iteration_, n_elites, seen_instances_,
                                              options_.elitist_new_instances);
      if (options_.nb_configurations <= 0) break;
      // irace's nbConfigurations: that many when the budget allows it; else the iteration is
      // skipped (its budget goes to the next ones), or, in the last one, the run stops.
      if (options_.nb_configurations <= n_conf) {
        n_conf = options_.nb_configurations;
        break;
      }
      if (budget >= remaining_budget_) return false;
    }
    if (n_conf <= options_.min_survivors) return false;
    if (!first_race_ && n_conf <= n_elites) return false;
    const std::int64_t mu = std::max(options_.mu, options_.first_test);
    if ((n_conf - n_elites) * mu + n_elites * std::min<std::int64_t>(options_.elitist_new_instances, mu) > budget) {
      return false;
    }
    std::vector<std::uint64_t> members;
    if (first_race_) {
      // The given configurations first (all of them), then uniform samples up to n_conf.
      std::vector<Configuration> drawn;
      for (std::int64_t i = static_cast<std::int64_t>(initial_.size()); i < n_conf; ++i) {
        std::optional<Configuration> c = SampleUniformAllowed(space_, forbidden_, rng_);
        if (!c) {
          all_forbidden_ = true;
          return false;
        }
        drawn.push_back(*std::move(c));
      }
      for (const Configuration& c : initial_) members.push_back(AddCandidate(c, 0));
      for (Configuration& c : drawn) members.push_back(AddCandidate(std::move(c), 0));
    } else {
      const int n_new = static_cast<int>(n_conf - n_elites);
      std::map<std::uint64_t, Model> updated;
      for (std::uint64_t e : elites_) {
        auto own = models_.find(e);
        const bool has_own = own != models_.end();
        const Model& base = has_own ? own->second : models_.at(Get(e).parent);
        updated[e] = UpdateModel(space_, Get(e).config, base, has_own, iteration_, nb_iterations_, n_new);
      }
      models_ = std::move(updated);
      auto sampled = SampleNew(n_new);
      if (!sampled) return false;
      std::vector<std::pair<std::uint64_t, Configuration>> fresh = *std::move(sampled);
      // Soft restart: when sampled configurations duplicate (nearly) each other or an elite,
      // widen the models of the elites involved and sample once more.
      std::vector<const Configuration*> all;  // candidates_ and fresh stay as they are meanwhile
      std::vector<std::uint64_t> owner;  // elite whose model made it
      for (std::uint64_t e : elites_) {
        all.push_back(&Get(e).config);
        owner.push_back(e);
      }
      for (const auto& [parent, config] : fresh) {
        all.push_back(&config);
        owner.push_back(parent);
      }
      const std::vector<int> similar = options_.soft_restart
                                           ? SimilarConfigurations(space_, all, options_.soft_restart_threshold)
                                           : std::vector<int>{};
      if (!similar.empty()) {
        std::vector<std::uint64_t> restart;
        for (int i : similar) restart.push_back(owner[i]);
        std::sort(restart.begin(), restart.end());
        restart.erase(std::unique(restart.begin(), restart.end()), restart.end());
        for (std::uint64_t e : restart) models_[e] = RestartModel(space_, models_[e], n_new);
        ++soft_restarts_;
        sampled = SampleNew(n_new);
        if (!sampled) return false;
        fresh = *std::move(sampled);
      }
      members = elites_;
      for (auto& [parent, config] : fresh) members.push_back(AddCandidate(std::move(config), parent));
    }
    StartRace(std::move(members), budget);
    return true;
  }

  // n configurations sampled about the elites; nullopt when one could not be (every draw forbidden).
  std::optional<std::vector<std::pair<std::uint64_t, Configuration>>> SampleNew(int n) {
    std::vector<EliteModel> elites;
    for (std::uint64_t e : elites_) elites.push_back({&Get(e).config, &models_.at(e)});
    std::vector<std::pair<std::uint64_t, Configuration>> out;
    for (int s = 0; s < n; ++s) {
      auto sample = SampleAroundElites(space_, elites, forbidden_, rng_);
      if (!sample) {
        all_forbidden_ = true;
        return std::nullopt;
      }
      out.emplace_back(elites_[sample->first], std::move(sample->second));
    }
    return out;
  }

  // ---- The race of an iteration ----

  // The race's instances: in the first race every row; later the new instance first, then
  // the old ones in a random order, then the rest.
  void StartRace(std::vector<std::uint64_t> members, std::int64_t budget) {
    const std::int64_t wanted = CeilDiv(remaining_budget_, options_.min_survivors);
    const std::int64_t unseen = static_cast<std::int64_t>(instances_.size()) - seen_instances_;
    if (unseen < std::min(wanted, kRowsAtOnce / 2)) AddInstances(std::min(wanted, kRowsAtOnce));
    const int total = static_cast<int>(instances_.size());
    std::vector<int> order;
    order.reserve(static_cast<size_t>(total));
    if (first_race_) {
      for (int r = 0; r < total; ++r) order.push_back(r);
    } else {
      const int fresh_end = std::min(total, seen_instances_ + options_.elitist_new_instances);
      for (int r = seen_instances_; r < fresh_end; ++r) order.push_back(r);
      std::vector<int> old(seen_instances_);
      std::iota(old.begin(), old.end(), 0);
      if (options_.sample_instances) {
        for (int i = seen_instances_ - 1; i > 0; --i) std::swap(old[i], old[rng_.UniformInt(0, i)]);
      }
      order.insert(order.end(), old.begin(), old.end());
      for (int r = fresh_end; r < total; ++r) order.push_back(r);
    }
    race_ = Race(std::move(members), std::move(order), budget, seen_instances_, candidates_);
    in_race_ = true;
  }

  // Moves the race to its next step and creates that step's tasks, or ends the race.
  void NextStep() {
    const std::optional<std::vector<int>> execute = race_.NextStep(options_, candidates_);
    if (!execute) return EndRace();
    batch_.clear();
    batch_results_ = 0;
    for (int m : *execute) batch_.push_back({next_task_id_++, m, false, 0.0});
    tasks_created_ += static_cast<std::int64_t>(execute->size());
  }

  // All results of the step are in: store them, then the race tests and eliminates.
  void FinishStep() {
    const int row = race_.current_row();
    for (const PendingTask& t : batch_) {
      Candidate& c = Get(race_.members()[t.member]);
      if (static_cast<int>(c.costs.size()) <= row) c.costs.resize(row + 1, kNaN);
      c.costs[row] = t.cost;
    }
    const auto evaluated = static_cast<std::int64_t>(batch_.size());
    batch_.clear();
    batch_results_ = 0;
    race_.FinishStep(evaluated, options_, candidates_);
  }

  void EndRace() {
    in_race_ = false;
    seen_instances_ = std::max(seen_instances_, race_.RowsWithResults(candidates_));
    elites_ = race_.Elites(options_, candidates_);
    remaining_budget_ -= race_.used();
    if (first_race_) {
      for (std::uint64_t e : elites_) models_[e] = InitialModel(space_, Get(e).config);
    }
    first_race_ = false;
  }

  proto::EngineConfig config_;
  ParameterSpace space_;
  FRaceOptions options_;
  Rng rng_;
  int n_param_ = 0;
  int nb_iterations_ = 0;
  int iteration_ = 0;
  bool first_race_ = true;
  bool in_race_ = false;
  bool done_ = false;
  std::int64_t remaining_budget_ = 0;
  std::int64_t tasks_created_ = 0;
  int seen_instances_ = 0;  // rows 0..seen-1 have results (irace's nrow(experiments))
  int soft_restarts_ = 0;
  std::vector<InstanceRow> instances_;
  std::vector<Configuration> initial_;  // config_.initial_configurations, parsed
  ForbiddenConfigurations forbidden_;    // config_.forbidden, parsed
  bool all_forbidden_ = false;  // a sampling gave up (kForbiddenDraws): Iterated F-race stopped
  std::vector<Candidate> candidates_;  // id - 1
  std::map<std::uint64_t, Model> models_;  // by elite id
  std::vector<std::uint64_t> elites_;      // best first
  Race race_;
  std::vector<PendingTask> batch_;  // the current step's tasks, consecutive ids
  int batch_results_ = 0;
  std::uint64_t next_task_id_ = 1;
  std::uint64_t next_unhanded_task_id_ = 1;
  std::vector<EvaluationResult> log_;
};

absl::StatusOr<ParameterSpace> SpaceFor(const proto::EngineConfig& config) {
  std::string_view text = config.parameter_space();
  if (text.empty()) {
    if (config.method() == proto::METHOD_IRACE) {
      return absl::InvalidArgumentError("parameter_space: empty (METHOD_IRACE needs an irace parameters file)");
    }
    text = shepherd::PistacchioSpaceText();
    if (text.empty()) {
      return absl::FailedPreconditionError(
          "parameter_space: Pistacchio's space (configs/pistacchio/parameters.txt) was not compiled in");
    }
  }
  const int digits = config.frace().digits();
  auto space = ParameterSpace::ParseIrace(text, digits > 0 && digits <= 15 ? digits : 4);
  if (!space.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("parameter_space: ", space.status().message()));
  }
  return space;
}

absl::StatusOr<std::unique_ptr<FRaceEngine>> Build(const proto::EngineConfig& config) {
  auto space = SpaceFor(config);
  if (!space.ok()) return space.status();
  auto engine = std::make_unique<FRaceEngine>(config, std::move(*space));
  if (absl::Status s = engine->Init(); !s.ok()) return s;
  if (absl::Status s = engine->Start(); !s.ok()) return s;
  return engine;
}

}  // namespace

absl::StatusOr<std::unique_ptr<Engine>> CreateFRaceEngine(const proto::EngineConfig& config) {
  auto engine = Build(config);
  if (!engine.ok()) return engine.status();
  return std::unique_ptr<Engine>(std::move(*engine));
}

absl::StatusOr<std::unique_ptr<Engine>> RestoreFRaceEngine(const proto::EngineState& state) {
  proto::FRaceState saved;
  if (!saved.ParseFromString(state.engine_data())) {
    return absl::DataLossError("engine state: cannot parse FRaceState");
  }
  auto engine = Build(state.config());
  if (!engine.ok()) return engine.status();
  if (absl::Status s = (*engine)->Replay(saved); !s.ok()) return s;
  return std::unique_ptr<Engine>(std::move(*engine));
}

std::string_view PistacchioSpaceText() { return shepherd::PistacchioSpaceText(); }

std::optional<RaceSnapshot> InspectRace(const Engine& engine) {
  const auto* frace = dynamic_cast<const FRaceEngine*>(&engine);
  if (frace == nullptr) return std::nullopt;
  return frace->Snapshot();
}

}  // namespace shepherd::engine
