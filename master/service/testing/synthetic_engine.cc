#include "shepherd/service/testing/synthetic_engine.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "shepherd/common/rng.h"

namespace shepherd::service::testing {
namespace {

constexpr std::uint32_t kFormat = 7001;  // this engine's EngineState.format_version

struct Task {
  engine::EvaluationTask task;
  bool has_result = false;
  bool returned = false;  // not saved: a restored engine re-issues every task without result
  double cost = 0.0;
};

class SyntheticEngine final : public engine::Engine {
 public:
  explicit SyntheticEngine(const proto::EngineConfig& config) : config_(config) {
    population_ = config.evolution().population() > 0 ? config.evolution().population() : 8;
    seeds_ = config.evolution().seeds_per_generation() > 0
                 ? config.evolution().seeds_per_generation()
                 : 3;
    rng_ = Rng(config.seed());
  }

  std::vector<engine::EvaluationTask> TakeReadyTasks() override {
    if (current_.empty() && budget_used_ < config_.budget()) NewGeneration();
    std::vector<engine::EvaluationTask> out;
    for (Task& t : current_) {
      if (!t.returned && !t.has_result) {
        t.returned = true;
        out.push_back(t.task);
      }
    }
    return out;
  }

  absl::Status AddResult(const engine::EvaluationResult& r) override {
    if (!std::isfinite(r.cost)) {
      return absl::InvalidArgumentError(absl::StrCat("task ", r.task_id, ": non-finite cost"));
    }
    if (current_.empty() || r.task_id < current_.front().task.id ||
        r.task_id > current_.back().task.id) {
      return absl::FailedPreconditionError(absl::StrCat("unknown task ", r.task_id));
    }
    Task& t = current_[r.task_id - current_.front().task.id];
    if (t.has_result) {
      return absl::FailedPreconditionError(absl::StrCat("second result for task ", r.task_id));
    }
    t.has_result = true;
    t.cost = r.cost;
    ++results_;
    if (++completed_in_generation_ == current_.size()) FinishGeneration();
    return absl::OkStatus();
  }

  bool Done() const override { return budget_used_ >= config_.budget() && current_.empty(); }

  engine::Progress GetProgress() const override {
    engine::Progress p;
    p.budget = config_.budget();
    p.budget_used = budget_used_;
    p.results = results_;
    p.iteration = generation_;
    p.best = BestDesign();
    return p;
  }

  std::optional<engine::Design> BestDesign() const override {
    if (best_.evaluations == 0) return std::nullopt;
    return best_;
  }

  proto::EngineState SaveState() const override {
    std::ostringstream out;
    out.precision(17);
    const Rng::State& s = rng_.state();
    out << s[0] << ' ' << s[1] << ' ' << s[2] << ' ' << s[3] << '\n'
        << next_task_ << ' ' << next_candidate_ << ' ' << budget_used_ << ' ' << results_ << ' '
        << generation_ << '\n'
        << best_.evaluations << ' ' << best_.candidate << ' ' << best_.estimated_cost << ' '
        << best_.controller.size() << ' ' << best_.controller << '\n'
        << current_.size() << '\n';
    for (const Task& t : current_) {
      out << t.task.id << ' ' << t.task.candidate << ' ' << t.task.instance_index << ' '
          << t.task.seed << ' ' << t.has_result << ' ' << t.cost << ' ' << t.task.instance << ' '
          << t.task.controller.size() << ' ' << t.task.controller << '\n';
    }
    proto::EngineState state;
    state.set_format_version(kFormat);
    *state.mutable_config() = config_;
    state.set_engine_data(out.str());
    return state;
  }

  absl::Status Load(const std::string& data) {
    std::istringstream in(data);
    Rng::State s{};
    in >> s[0] >> s[1] >> s[2] >> s[3];
    rng_ = Rng::FromState(s);
    std::size_t n = 0, len = 0;
    in >> next_task_ >> next_candidate_ >> budget_used_ >> results_ >> generation_;
    in >> best_.evaluations >> best_.candidate >> best_.estimated_cost >> len;
    in.get();
    best_.controller.resize(len);
    in.read(best_.controller.data(), static_cast<std::streamsize>(len));
    in >> n;
    if (!in || n > 1000000) return absl::DataLossError("synthetic engine state is corrupt");
    current_.resize(n);
    completed_in_generation_ = 0;
    for (Task& t : current_) {
      in >> t.task.id >> t.task.candidate >> t.task.instance_index >> t.task.seed >>
          t.has_result >> t.cost >> t.task.instance >> len;
      in.get();
      t.task.controller.resize(len);
      in.read(t.task.controller.data(), static_cast<std::streamsize>(len));
      if (t.has_result) ++completed_in_generation_;
    }
    if (!in) return absl::DataLossError("synthetic engine state is truncated");
    return absl::OkStatus();
  }

 private:
  void NewGeneration() {
    ++generation_;
    std::int64_t room = config_.budget() - budget_used_;
    const std::string instance =
        config_.instances().empty() ? std::string("synthetic") : config_.instances(0);
    completed_in_generation_ = 0;
    for (int c = 0; c < population_ && room > 0; ++c) {
      double x[3];
      // Half the population explores, half refines the best so far.
      for (double& v : x) {
        v = (best_.evaluations > 0 && c % 2 == 0) ? -1.0 : rng_.Uniform();
      }
      if (x[0] < 0) {
        double b[3] = {0.5, 0.5, 0.5};
        std::sscanf(best_.controller.c_str(), "synthetic %lf %lf %lf", &b[0], &b[1], &b[2]);
        for (int k = 0; k < 3; ++k) x[k] = std::fmin(1.0, std::fmax(0.0, rng_.Normal(b[k], 0.1)));
      }
      const std::uint64_t candidate = ++next_candidate_;
      const std::string controller = absl::StrFormat("synthetic %.6f %.6f %.6f", x[0], x[1], x[2]);
      for (int s = 0; s < seeds_ && room > 0; ++s, --room) {
        Task t;
        t.task.id = ++next_task_;
        t.task.candidate = candidate;
        t.task.controller = controller;
        t.task.instance_index = s;
        t.task.instance = instance;
        t.task.seed = rng_.NextU64() >> 11;  // below 2^53 (seeds.h)
        current_.push_back(std::move(t));
        ++budget_used_;
      }
    }
  }

  void FinishGeneration() {
    // Mean cost per candidate; the generation's best replaces the overall best if lower.
    std::size_t i = 0;
    while (i < current_.size()) {
      std::size_t j = i;
      double sum = 0;
      while (j < current_.size() && current_[j].task.candidate == current_[i].task.candidate) {
        sum += current_[j].cost;
        ++j;
      }
      const double mean = sum / static_cast<double>(j - i);
      if (best_.evaluations == 0 || mean < best_.estimated_cost) {
        best_.candidate = current_[i].task.candidate;
        best_.controller = current_[i].task.controller;
        best_.estimated_cost = mean;
        best_.evaluations = static_cast<int>(j - i);
      }
      i = j;
    }
    current_.clear();
    completed_in_generation_ = 0;
  }

  proto::EngineConfig config_;
  int population_ = 8;
  int seeds_ = 3;
  Rng rng_;
  std::uint64_t next_task_ = 0;
  std::uint64_t next_candidate_ = 0;
  std::int64_t budget_used_ = 0;
  std::int64_t results_ = 0;
  int generation_ = 0;
  engine::Design best_;
  std::vector<Task> current_;
  std::size_t completed_in_generation_ = 0;
};

}  // namespace

absl::StatusOr<std::unique_ptr<engine::Engine>> CreateSyntheticEngine(
    const proto::EngineConfig& config) {
  if (config.budget() <= 0) {
    return absl::InvalidArgumentError(absl::StrCat("budget: must be > 0, got ", config.budget()));
  }
  return std::make_unique<SyntheticEngine>(config);
}

absl::StatusOr<std::unique_ptr<engine::Engine>> RestoreSyntheticEngine(
    const proto::EngineState& state) {
  if (state.format_version() != kFormat) {
    return absl::InvalidArgumentError(
        absl::StrCat("not a synthetic engine state (format ", state.format_version(), ")"));
  }
  auto e = std::make_unique<SyntheticEngine>(state.config());
  if (absl::Status st = e->Load(state.engine_data()); !st.ok()) return st;
  return std::unique_ptr<engine::Engine>(std::move(e));
}

}  // namespace shepherd::service::testing

namespace shepherd::service {

EngineFactory SyntheticEngineFactory() {
  return {testing::CreateSyntheticEngine, testing::RestoreSyntheticEngine};
}

}  // namespace shepherd::service
