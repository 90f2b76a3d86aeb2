// Iterated F-race (SPEC 6; irace 3.5's irace_run and race with its defaults: elitist,
// soft restart, Friedman test, no capping).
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
#include <string>
#include <string_view>
#include <vector>

#include "absl/strings/str_cat.h"
#include "engine_internal.h"
#include "shepherd/common/parameter_space.h"
#include "shepherd/common/pistacchio_space.h"
#include "shepherd/common/rng.h"
#include "shepherd/engine/frace.h"
#include "shepherd/engine/sampling.h"
#include "shepherd/engine/statistics.h"

namespace shepherd::engine {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Options {
  int iterations = 0;  // 0: derived, and more are added while budget is left
  int min_survivors = 0;
  int first_test = 5;
  int each_test = 1;
  int mu = 5;
  double confidence = 0.95;
  int elitist_new_instances = 1;
  int elitist_limit = 2;
  int max_configurations = 1024;
  double soft_restart_threshold = 1e-4;  // 10^-digits
};

struct InstanceRow {
  int instance = 0;        // index into EngineConfig.instances
  std::uint64_t seed = 0;
};

struct Candidate {
  std::uint64_t id = 0;
  Configuration config;
  std::uint64_t parent = 0;  // 0: sampled uniformly
  std::vector<double> costs;  // per global instance row, NaN where not evaluated
  double Cost(int row) const {
    return row < static_cast<int>(costs.size()) ? costs[row] : kNaN;
  }
};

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
        f.elitist_new_instances() < 0 || f.max_configurations() < 0 || f.confidence() < 0 ||
        f.confidence() >= 1) {
      return absl::InvalidArgumentError("frace: options must be >= 0 and confidence < 1");
    }
    if (config_.instances_size() == 0) return absl::InvalidArgumentError("instances: none given");
    n_param_ = space_.NumFreeParameters();
    if (n_param_ < 1) return absl::InvalidArgumentError("parameter_space: no free parameter");
    const double derived = std::floor(2.0 + std::log2(static_cast<double>(n_param_)));
    options_.iterations = f.iterations();
    options_.min_survivors = f.min_survivors() > 0 ? f.min_survivors() : static_cast<int>(derived);
    if (f.first_test() > 0) options_.first_test = f.first_test();
    if (f.mu() > 0) options_.mu = f.mu();
    if (f.confidence() > 0) options_.confidence = f.confidence();
    if (f.elitist_new_instances() > 0) options_.elitist_new_instances = f.elitist_new_instances();
    if (f.max_configurations() > 0) options_.max_configurations = f.max_configurations();
    int digits = 4;
    for (const Parameter& p : space_.parameters()) {
      if (p.type == ParameterType::kReal) digits = p.digits;
    }
    options_.soft_restart_threshold = std::pow(10.0, -digits);
    nb_iterations_ = f.iterations() > 0 ? f.iterations() : static_cast<int>(derived);
    remaining_budget_ = config_.budget();
    const std::int64_t minimum = MinimumBudget();
    if (config_.budget() < minimum) {
      return absl::InvalidArgumentError(absl::StrCat(
          "budget: ", config_.budget(), " is too small for Iterated F-race over ", n_param_,
          " parameters (", nb_iterations_, " iterations, ", options_.min_survivors,
          " survivors): at least ", minimum, " needed"));
    }
    return absl::OkStatus();
  }

  void Start() {
    AddInstances(CeilDiv(config_.budget(), options_.min_survivors));
    Advance();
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
    d.controller = space_.ToCommandLine(c.config);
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
    proto::FRaceState f;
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
    s.step = race_.task + 1;
    s.members = race_.members;
    s.alive = race_.alive;
    s.protected_steps = race_.is_elite;
    s.elites = elites_;
    s.soft_restarts = soft_restarts_;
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
  static std::int64_t CeilDiv(std::int64_t a, std::int64_t b) { return (a + b - 1) / b; }

  // irace's computeMinimumBudget (elitist).
  std::int64_t MinimumBudget() const {
    const std::int64_t mu = std::max(options_.mu, options_.first_test);
    const std::int64_t each = options_.each_test, fresh = options_.elitist_new_instances;
    const std::int64_t iters = nb_iterations_;
    std::int64_t minimum = (options_.min_survivors + 1) * iters;
    if (iters > 5) {
      minimum *= mu + each + (iters - 5) * fresh + 5 * std::max(each, fresh);
    } else {
      minimum *= mu + each + (iters - 1) * std::max(each, fresh);
    }
    return minimum;
  }

  // irace's generateInstances: blocks of a random permutation of the instances, each entry
  // with its own seed, until n more rows exist.
  void AddInstances(std::int64_t n) {
    const int k = config_.instances_size();
    const std::int64_t blocks = CeilDiv(n, k);
    for (std::int64_t b = 0; b < blocks; ++b) {
      std::vector<int> perm(k);
      std::iota(perm.begin(), perm.end(), 0);
      for (int i = k - 1; i > 0; --i) std::swap(perm[i], perm[rng_.UniformInt(0, i)]);
      for (int i : perm) instances_.push_back({i, 0});
    }
    for (size_t r = instances_.size() - static_cast<size_t>(blocks * k); r < instances_.size(); ++r) {
      instances_[r].seed = static_cast<std::uint64_t>(rng_.UniformInt(1, 2147483647));
    }
  }

  EvaluationTask MakeTask(const PendingTask& t) const {
    const Candidate& c = candidates_[race_.members[t.member] - 1];
    const int row = race_.instances[race_.task];
    EvaluationTask out;
    out.id = t.id;
    out.candidate = c.id;
    out.controller = space_.ToCommandLine(c.config);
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

  std::int64_t NbConfigurations(std::int64_t budget, int iteration, std::int64_t n_elites,
                                std::int64_t n_old, std::int64_t n_new) const {
    const std::int64_t mu = std::max(options_.mu, options_.first_test);
    const std::int64_t each = options_.each_test;
    const std::int64_t n = std::max<std::int64_t>(mu + each * std::min(5, iteration),
                                                  CeilDiv(n_old + n_new, each) * each);
    return std::min<std::int64_t>((budget + n_elites * n_old) / n, options_.max_configurations);
  }

  // Plans and samples the next iteration; false when Iterated F-race stops.
  bool StartIteration() {
    ++iteration_;
    if (remaining_budget_ <= 0) return false;
    if (iteration_ > nb_iterations_) {
      if (options_.iterations != 0) return false;
      nb_iterations_ = iteration_;
    }
    const std::int64_t budget = remaining_budget_ / (nb_iterations_ - iteration_ + 1);
    const std::int64_t n_elites = static_cast<std::int64_t>(elites_.size());
    const std::int64_t n_conf =
        first_race_ ? NbConfigurations(budget, iteration_, 0, 0, 0)
                    : NbConfigurations(budget, iteration_, n_elites, seen_instances_,
                                       options_.elitist_new_instances);
    if (n_conf <= options_.min_survivors) return false;
    if (!first_race_ && n_conf <= n_elites) return false;
    const std::int64_t mu = std::max(options_.mu, options_.first_test);
    if ((n_conf - n_elites) * mu + n_elites * std::min<std::int64_t>(options_.elitist_new_instances, mu) > budget) {
      return false;
    }
    std::vector<std::uint64_t> members;
    if (first_race_) {
      for (std::int64_t i = 0; i < n_conf; ++i) members.push_back(AddCandidate(SampleUniform(space_, rng_), 0));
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
      std::vector<std::pair<std::uint64_t, Configuration>> fresh = SampleNew(n_new);
      // Soft restart: when sampled configurations duplicate (nearly) each other or an elite,
      // widen the models of the elites involved and sample once more.
      std::vector<Configuration> all;
      std::vector<std::uint64_t> owner;  // elite whose model made it
      for (std::uint64_t e : elites_) {
        all.push_back(Get(e).config);
        owner.push_back(e);
      }
      for (const auto& [parent, config] : fresh) {
        all.push_back(config);
        owner.push_back(parent);
      }
      const std::vector<int> similar = SimilarConfigurations(space_, all, options_.soft_restart_threshold);
      if (!similar.empty()) {
        std::vector<std::uint64_t> restart;
        for (int i : similar) restart.push_back(owner[i]);
        std::sort(restart.begin(), restart.end());
        restart.erase(std::unique(restart.begin(), restart.end()), restart.end());
        for (std::uint64_t e : restart) models_[e] = RestartModel(space_, models_[e], n_new);
        ++soft_restarts_;
        fresh = SampleNew(n_new);
      }
      members = elites_;
      for (auto& [parent, config] : fresh) members.push_back(AddCandidate(std::move(config), parent));
    }
    StartRace(std::move(members), budget);
    return true;
  }

  std::vector<std::pair<std::uint64_t, Configuration>> SampleNew(int n) {
    // Parents are drawn with weights decreasing linearly with their rank.
    const int k = static_cast<int>(elites_.size());
    std::vector<double> weights(k);
    for (int i = 0; i < k; ++i) weights[i] = static_cast<double>(k - i) / (k * (k + 1) / 2.0);
    std::vector<std::pair<std::uint64_t, Configuration>> out;
    for (int s = 0; s < n; ++s) {
      const double u = rng_.Uniform();
      double cumulative = 0;
      int pick = k - 1;
      for (int i = 0; i < k; ++i) {
        cumulative += weights[i];
        if (u < cumulative) {
          pick = i;
          break;
        }
      }
      const std::uint64_t parent = elites_[pick];
      out.emplace_back(parent, SampleAround(space_, Get(parent).config, models_.at(parent), rng_));
    }
    return out;
  }

  // ---- One race (irace's race) ----

  struct Race {
    std::vector<std::uint64_t> members;
    std::vector<bool> alive;
    std::vector<int> is_elite;  // stored results an elite has not yet reached
    std::vector<int> instances;  // global rows in race order
    int task = -1;               // index of the current step in `instances`
    std::int64_t max_experiments = 0;
    std::int64_t used = 0;
    int no_elimination = 0;
    int old_instances = 0;       // rows seen before this race
    std::vector<int> executing_elites;  // members evaluated at this step that were elites
  };

  void StartRace(std::vector<std::uint64_t> members, std::int64_t budget) {
    race_ = Race();
    race_.members = std::move(members);
    race_.alive.assign(race_.members.size(), true);
    race_.is_elite.assign(race_.members.size(), 0);
    race_.max_experiments = budget;
    race_.old_instances = seen_instances_;
    const std::int64_t wanted = CeilDiv(remaining_budget_, options_.min_survivors);
    if (static_cast<std::int64_t>(instances_.size()) - seen_instances_ < wanted) AddInstances(wanted);
    const int total = static_cast<int>(instances_.size());
    if (first_race_) {
      for (int r = 0; r < total; ++r) race_.instances.push_back(r);
    } else {
      // The new instance first, then the old ones in a random order, then the rest.
      const int fresh_end = std::min(total, seen_instances_ + options_.elitist_new_instances);
      for (int r = seen_instances_; r < fresh_end; ++r) race_.instances.push_back(r);
      std::vector<int> old(seen_instances_);
      std::iota(old.begin(), old.end(), 0);
      for (int i = seen_instances_ - 1; i > 0; --i) std::swap(old[i], old[rng_.UniformInt(0, i)]);
      race_.instances.insert(race_.instances.end(), old.begin(), old.end());
      for (int r = fresh_end; r < total; ++r) race_.instances.push_back(r);
      for (size_t m = 0; m < race_.members.size(); ++m) {
        const Candidate& c = Get(race_.members[m]);
        int stored = 0;
        for (int r : race_.instances) stored += std::isnan(c.Cost(r)) ? 0 : 1;
        race_.is_elite[m] = stored;
      }
    }
    in_race_ = true;
  }

  bool AnyElite() const {
    return std::any_of(race_.is_elite.begin(), race_.is_elite.end(), [](int e) { return e > 0; });
  }

  // Every instance seen before the race has a result of some alive configuration.
  bool AllEliteInstancesEvaluated() const {
    for (int r = 0; r < race_.old_instances; ++r) {
      bool any = false;
      for (size_t m = 0; m < race_.members.size() && !any; ++m) {
        any = race_.alive[m] && !std::isnan(candidates_[race_.members[m] - 1].Cost(r));
      }
      if (!any) return false;
    }
    return true;
  }

  void DecrementElites(const std::vector<int>& executed) {
    for (size_t m = 0; m < race_.is_elite.size(); ++m) {
      if (race_.is_elite[m] > 0 &&
          std::find(executed.begin(), executed.end(), static_cast<int>(m)) == executed.end()) {
        --race_.is_elite[m];
      }
    }
  }

  // Moves the race to its next step and creates that step's tasks, or ends the race.
  void NextStep() {
    for (;;) {
      ++race_.task;
      if (race_.task >= static_cast<int>(race_.instances.size())) return EndRace();
      const int current = race_.task + 1;  // irace's 1-based current.task
      const int row = race_.instances[race_.task];
      std::vector<int> alive, execute;
      for (size_t m = 0; m < race_.members.size(); ++m) {
        if (race_.alive[m]) alive.push_back(static_cast<int>(m));
      }
      execute = alive;
      if (AnyElite()) {
        execute.clear();
        for (int m : alive) {
          if (std::isnan(Get(race_.members[m]).Cost(row))) execute.push_back(m);
        }
        if (execute.empty()) {
          DecrementElites({});
          continue;
        }
      }
      const auto n_alive = static_cast<int>(alive.size());
      const auto n_execute = static_cast<std::int64_t>(execute.size());
      if (current > options_.first_test) {
        if (n_alive <= options_.min_survivors && AllEliteInstancesEvaluated()) return EndRace();
        if ((current - 1) % options_.each_test == 0 &&
            race_.used + n_execute * options_.each_test > race_.max_experiments &&
            AllEliteInstancesEvaluated()) {
          return EndRace();
        }
      }
      if (options_.elitist_limit != 0 && race_.no_elimination >= options_.elitist_limit &&
          AllEliteInstancesEvaluated()) {
        return EndRace();
      }
      // Never beyond the iteration's budget (irace's checks make this rare).
      if (race_.used + n_execute > race_.max_experiments) return EndRace();
      race_.executing_elites.clear();
      for (int m : execute) {
        if (race_.is_elite[m] > 0) race_.executing_elites.push_back(m);
      }
      batch_.clear();
      batch_results_ = 0;
      for (int m : execute) batch_.push_back({next_task_id_++, m, false, 0.0});
      tasks_created_ += n_execute;
      return;
    }
  }

  // All results of the step are in: store them, test, eliminate.
  void FinishStep() {
    const int row = race_.instances[race_.task];
    for (const PendingTask& t : batch_) {
      Candidate& c = Get(race_.members[t.member]);
      if (static_cast<int>(c.costs.size()) <= row) c.costs.resize(row + 1, kNaN);
      c.costs[row] = t.cost;
    }
    race_.used += static_cast<std::int64_t>(batch_.size());
    batch_.clear();
    batch_results_ = 0;
    DecrementElites(race_.executing_elites);
    const int current = race_.task + 1;
    std::vector<int> alive;
    for (size_t m = 0; m < race_.members.size(); ++m) {
      if (race_.alive[m]) alive.push_back(static_cast<int>(m));
    }
    std::vector<bool> survives = race_.alive;
    if (current >= options_.first_test && current % options_.each_test == 0 && alive.size() > 1) {
      std::vector<std::vector<double>> rows;
      for (int t = 0; t <= race_.task; ++t) {
        std::vector<double> values;
        for (int m : alive) values.push_back(Get(race_.members[m]).Cost(race_.instances[t]));
        rows.push_back(std::move(values));
      }
      const RaceTestResult test = RaceTest(rows, options_.confidence);
      for (size_t a = 0; a < alive.size(); ++a) survives[alive[a]] = test.survives[a];
    }
    for (size_t m = 0; m < race_.members.size(); ++m) {
      race_.alive[m] = survives[m] || race_.is_elite[m] > 0;
    }
    const auto n_alive_after = std::count(race_.alive.begin(), race_.alive.end(), true);
    if (!AnyElite() && current > options_.first_test && current % options_.each_test == 0) {
      race_.no_elimination =
          n_alive_after == static_cast<std::ptrdiff_t>(alive.size()) ? race_.no_elimination + 1 : 0;
    }
  }

  // irace's overall.ranks: configurations with more instances rank first; within a group of
  // equal counts, Friedman rank sums over the rows they all have.
  std::vector<double> OverallRanks(const std::vector<int>& members) const {
    std::vector<int> rows;
    for (int r : race_.instances) {
      for (std::uint64_t id : race_.members) {
        if (!std::isnan(candidates_[id - 1].Cost(r))) {
          rows.push_back(r);
          break;
        }
      }
    }
    std::vector<double> ranks(members.size(), std::numeric_limits<double>::infinity());
    if (members.size() == 1) {
      ranks[0] = 1;
      return ranks;
    }
    std::vector<int> counts(members.size());
    for (size_t i = 0; i < members.size(); ++i) {
      for (int r : rows) counts[i] += std::isnan(candidates_[race_.members[members[i]] - 1].Cost(r)) ? 0 : 1;
    }
    std::vector<int> distinct = counts;
    std::sort(distinct.rbegin(), distinct.rend());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    double last = 0;
    for (int k : distinct) {
      std::vector<size_t> group;
      for (size_t i = 0; i < members.size(); ++i) {
        if (counts[i] == k) group.push_back(i);
      }
      std::vector<double> r(group.size(), 1.0);
      if (group.size() > 1) {
        std::fill(r.begin(), r.end(), 0.0);
        for (int row : rows) {
          std::vector<double> values;
          bool complete = true;
          for (size_t g : group) {
            const double v = candidates_[race_.members[members[g]] - 1].Cost(row);
            if (std::isnan(v)) complete = false;
            values.push_back(v);
          }
          if (!complete) continue;
          const std::vector<double> rr = AverageRanks(values);
          for (size_t g = 0; g < group.size(); ++g) r[g] += rr[g];
        }
      }
      double top = 0;
      for (size_t g = 0; g < group.size(); ++g) {
        ranks[group[g]] = r[g] + last;
        top = std::max(top, ranks[group[g]]);
      }
      last = top;
    }
    return ranks;
  }

  void EndRace() {
    in_race_ = false;
    std::vector<int> alive;
    for (size_t m = 0; m < race_.members.size(); ++m) {
      if (race_.alive[m]) alive.push_back(static_cast<int>(m));
    }
    const std::vector<double> ranks = OverallRanks(alive);
    for (int r : race_.instances) {
      for (std::uint64_t id : race_.members) {
        if (!std::isnan(Get(id).Cost(r))) {
          seen_instances_ = std::max(seen_instances_, r + 1);
          break;
        }
      }
    }
    // irace's extractElites: drop duplicated configurations (keeping the oldest), then the
    // best min(alive, minimum survivors) by rank, ties by id.
    std::vector<std::pair<std::uint64_t, double>> by_id;
    for (size_t a = 0; a < alive.size(); ++a) by_id.push_back({race_.members[alive[a]], ranks[a]});
    std::sort(by_id.begin(), by_id.end());
    std::vector<std::pair<std::uint64_t, double>> unique;
    for (const auto& [id, rank] : by_id) {
      const Configuration& c = Get(id).config;
      const bool duplicate = std::any_of(unique.begin(), unique.end(), [&](const auto& u) {
        const Configuration& o = Get(u.first).config;
        for (size_t i = 0; i < c.size(); ++i) {
          if (IsInactive(c[i]) != IsInactive(o[i]) || (!IsInactive(c[i]) && c[i] != o[i])) return false;
        }
        return true;
      });
      if (!duplicate) unique.push_back({id, rank});
    }
    std::stable_sort(unique.begin(), unique.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const size_t n_elites = std::min(unique.size(), std::min(alive.size(), static_cast<size_t>(options_.min_survivors)));
    elites_.clear();
    for (size_t i = 0; i < n_elites; ++i) elites_.push_back(unique[i].first);
    remaining_budget_ -= race_.used;
    if (first_race_) {
      for (std::uint64_t e : elites_) models_[e] = InitialModel(space_, Get(e).config);
    }
    first_race_ = false;
  }

  proto::EngineConfig config_;
  ParameterSpace space_;
  Options options_;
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
  auto space = ParameterSpace::ParseIrace(text);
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
  engine->Start();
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
