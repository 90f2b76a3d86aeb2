#include "race.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "engine_internal.h"
#include "shepherd/common/statistics.h"
#include "shepherd/engine/elimination.h"

namespace shepherd::engine {
namespace {

// A hash of a configuration that equal configurations share (inactive values alike, 0 == -0).
std::uint64_t ConfigurationHash(const Configuration& c) {
  std::uint64_t h = 1469598103934665603ull;
  for (double v : c) {
    std::uint64_t bits = 0;
    if (IsInactive(v)) {
      bits = 1;
    } else {
      const double x = v == 0 ? 0.0 : v;
      std::memcpy(&bits, &x, sizeof bits);
    }
    h = (h ^ bits) * 1099511628211ull;
  }
  return h;
}

}  // namespace

Race::Race(std::vector<std::uint64_t> members, std::vector<int> instances, std::int64_t budget,
           int old_instances, const std::vector<Candidate>& candidates)
    : members_(std::move(members)),
      instances_(std::move(instances)),
      max_experiments_(budget),
      old_instances_(old_instances) {
  alive_.assign(members_.size(), true);
  is_elite_.assign(members_.size(), 0);
  // New configurations have no results, so only elites get a count. Only the rows below
  // ResultRows() can hold one: marking them once keeps this linear in the rows, not in
  // members x rows (the planned rows grow with the budget).
  const int limit = ResultRows(candidates);
  std::vector<char> in_race(limit, 0);
  for (int r : instances_) {
    if (r < limit) in_race[r] = 1;
  }
  for (size_t m = 0; m < members_.size(); ++m) {
    const Candidate& c = candidates[members_[m] - 1];
    int stored = 0;
    for (size_t r = 0; r < c.costs.size(); ++r) stored += in_race[r] && !std::isnan(c.costs[r]) ? 1 : 0;
    is_elite_[m] = stored;
  }
}

int Race::ResultRows(const std::vector<Candidate>& candidates) const {
  size_t rows = 0;
  for (std::uint64_t id : members_) rows = std::max(rows, candidates[id - 1].costs.size());
  return static_cast<int>(rows);
}

bool Race::AnyElite() const {
  return std::any_of(is_elite_.begin(), is_elite_.end(), [](int e) { return e > 0; });
}

// Every instance seen before the race has a result of some alive configuration.
bool Race::AllEliteInstancesEvaluated(const std::vector<Candidate>& candidates) const {
  for (int r = 0; r < old_instances_; ++r) {
    bool any = false;
    for (size_t m = 0; m < members_.size() && !any; ++m) {
      any = alive_[m] && !std::isnan(candidates[members_[m] - 1].Cost(r));
    }
    if (!any) return false;
  }
  return true;
}

void Race::DecrementElites(const std::vector<int>& executed) {
  for (size_t m = 0; m < is_elite_.size(); ++m) {
    if (is_elite_[m] > 0 &&
        std::find(executed.begin(), executed.end(), static_cast<int>(m)) == executed.end()) {
      --is_elite_[m];
    }
  }
}

std::vector<int> Race::AliveMembers() const {
  std::vector<int> alive;
  AliveMembers(alive);
  return alive;
}

void Race::AliveMembers(std::vector<int>& alive) const {
  alive.clear();
  for (size_t m = 0; m < members_.size(); ++m) {
    if (alive_[m]) alive.push_back(static_cast<int>(m));
  }
}

std::optional<std::vector<int>> Race::NextStep(const FRaceOptions& options,
                                               const std::vector<Candidate>& candidates) {
  for (;;) {
    ++task_;
    if (task_ >= static_cast<int>(instances_.size())) return std::nullopt;
    const int current = task_ + 1;  // irace's 1-based current.task
    const int row = instances_[task_];
    std::vector<int>& alive = alive_scratch_;
    AliveMembers(alive);
    std::vector<int> execute = alive;
    if (AnyElite()) {
      execute.clear();
      for (int m : alive) {
        if (std::isnan(candidates[members_[m] - 1].Cost(row))) execute.push_back(m);
      }
      if (execute.empty()) {
        DecrementElites({});
        continue;
      }
    }
    const auto n_alive = static_cast<int>(alive.size());
    const auto n_execute = static_cast<std::int64_t>(execute.size());
    if (current > options.first_test) {
      if (n_alive <= options.min_survivors && AllEliteInstancesEvaluated(candidates)) {
        return std::nullopt;
      }
      if ((current - 1) % options.each_test == 0 &&
          used_ + n_execute * options.each_test > max_experiments_ &&
          AllEliteInstancesEvaluated(candidates)) {
        return std::nullopt;
      }
    }
    if (options.elitist_limit != 0 && no_elimination_ >= options.elitist_limit &&
        AllEliteInstancesEvaluated(candidates)) {
      return std::nullopt;
    }
    // Never beyond the iteration's budget (irace's checks make this rare).
    if (used_ + n_execute > max_experiments_) return std::nullopt;
    executing_elites_.clear();
    for (int m : execute) {
      if (is_elite_[m] > 0) executing_elites_.push_back(m);
    }
    return execute;
  }
}

void Race::FinishStep(std::int64_t evaluated, const FRaceOptions& options,
                      const std::vector<Candidate>& candidates) {
  used_ += evaluated;
  DecrementElites(executing_elites_);
  const int current = task_ + 1;
  std::vector<int>& alive = alive_scratch_;
  AliveMembers(alive);
  std::vector<bool> survives = alive_;
  if (current >= options.first_test && current % options.each_test == 0 && alive.size() > 2) {
    // Friedman over rows 0..task_ of the alive members: a row's ranks do not change while the
    // alive members stay the same, so only the rows since the last test are ranked (added in
    // row order, the sums are FriedmanTest's to the bit).
    if (alive != friedman_members_) {
      friedman_members_ = alive;
      friedman_.Reset(alive.size());
    }
    std::vector<double>& values = test_row_;
    for (int t = static_cast<int>(friedman_.rows()); t <= task_; ++t) {
      values.clear();
      for (int m : alive) values.push_back(candidates[members_[m] - 1].Cost(instances_[t]));
      friedman_.AddRow(values);
    }
    const RaceTestResult test = FriedmanElimination(friedman_.Result(options.confidence), options.confidence);
    for (size_t a = 0; a < alive.size(); ++a) survives[alive[a]] = test.survives[a];
  } else if (current >= options.first_test && current % options.each_test == 0 && alive.size() > 1) {
    std::vector<std::vector<double>> rows;
    for (int t = 0; t <= task_; ++t) {
      std::vector<double> pair;
      for (int m : alive) pair.push_back(candidates[members_[m] - 1].Cost(instances_[t]));
      rows.push_back(std::move(pair));
    }
    const RaceTestResult test = RaceTest(rows, options.confidence);
    for (size_t a = 0; a < alive.size(); ++a) survives[alive[a]] = test.survives[a];
  }
  for (size_t m = 0; m < members_.size(); ++m) {
    alive_[m] = survives[m] || is_elite_[m] > 0;
  }
  const auto n_alive_after = std::count(alive_.begin(), alive_.end(), true);
  if (!AnyElite() && current > options.first_test && current % options.each_test == 0) {
    no_elimination_ =
        n_alive_after == static_cast<std::ptrdiff_t>(alive.size()) ? no_elimination_ + 1 : 0;
  }
}

// irace's overall.ranks: configurations with more instances rank first; within a group of
// equal counts, Friedman rank sums over the rows they all have.
std::vector<double> Race::OverallRanks(const std::vector<int>& members,
                                       const std::vector<Candidate>& candidates) const {
  std::vector<int> rows;
  const int limit = ResultRows(candidates);
  for (int r : instances_) {
    if (r >= limit) continue;  // no member has a result there
    for (std::uint64_t id : members_) {
      if (!std::isnan(candidates[id - 1].Cost(r))) {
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
    for (int r : rows) counts[i] += std::isnan(candidates[members_[members[i]] - 1].Cost(r)) ? 0 : 1;
  }
  std::vector<int> distinct = counts;
  std::sort(distinct.rbegin(), distinct.rend());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  double last = 0;
  FriedmanSums sums;
  std::vector<double> values;
  for (int k : distinct) {
    std::vector<size_t> group;
    for (size_t i = 0; i < members.size(); ++i) {
      if (counts[i] == k) group.push_back(i);
    }
    std::vector<double> r(group.size(), 1.0);
    if (group.size() > 1) {
      // The rank sums over the rows the whole group has (FriedmanSums adds AverageRanks).
      sums.Reset(group.size());
      for (int row : rows) {
        values.clear();
        bool complete = true;
        for (size_t g : group) {
          const double v = candidates[members_[members[g]] - 1].Cost(row);
          if (std::isnan(v)) complete = false;
          values.push_back(v);
        }
        if (complete) sums.AddRow(values);
      }
      r = sums.rank_sums();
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

std::vector<std::uint64_t> Race::Elites(const FRaceOptions& options,
                                        const std::vector<Candidate>& candidates) const {
  const std::vector<int> alive = AliveMembers();
  const std::vector<double> ranks = OverallRanks(alive, candidates);
  // irace's extractElites: drop duplicated configurations (keeping the oldest), then the
  // best min(alive, minimum survivors) by rank, ties by id.
  // Two configurations are duplicates when every value is equal or both are inactive; only
  // configurations of one ConfigurationHash can be, so each is compared with the kept ones of
  // its hash (sorted by hash, then id: the oldest of a kind comes first).
  const auto same = [&](std::uint64_t x, std::uint64_t y) {
    const Configuration& c = candidates[x - 1].config;
    const Configuration& o = candidates[y - 1].config;
    for (size_t i = 0; i < c.size(); ++i) {
      if (IsInactive(c[i]) != IsInactive(o[i]) || (!IsInactive(c[i]) && c[i] != o[i])) return false;
    }
    return true;
  };
  struct Entry {
    std::uint64_t hash, id;
    double rank;
    bool kept;
  };
  std::vector<Entry> entries;
  entries.reserve(alive.size());
  for (size_t a = 0; a < alive.size(); ++a) {
    const std::uint64_t id = members_[alive[a]];
    entries.push_back({ConfigurationHash(candidates[id - 1].config), id, ranks[a], false});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.hash != b.hash ? a.hash < b.hash : a.id < b.id;
  });
  for (size_t s = 0; s < entries.size();) {
    size_t e = s + 1;
    while (e < entries.size() && entries[e].hash == entries[s].hash) ++e;
    for (size_t k = s; k < e; ++k) {
      bool duplicate = false;
      for (size_t j = s; j < k && !duplicate; ++j) duplicate = entries[j].kept && same(entries[k].id, entries[j].id);
      entries[k].kept = !duplicate;
    }
    s = e;
  }
  std::vector<std::pair<std::uint64_t, double>> unique;  // by id, as irace keeps them
  for (const Entry& e : entries) {
    if (e.kept) unique.push_back({e.id, e.rank});
  }
  std::sort(unique.begin(), unique.end());
  std::stable_sort(unique.begin(), unique.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  const size_t n_elites = std::min(unique.size(), std::min(alive.size(), static_cast<size_t>(options.min_survivors)));
  std::vector<std::uint64_t> elites;
  for (size_t i = 0; i < n_elites; ++i) elites.push_back(unique[i].first);
  return elites;
}

int Race::RowsWithResults(const std::vector<Candidate>& candidates) const {
  int rows = 0;
  const int limit = ResultRows(candidates);
  for (int r : instances_) {
    if (r >= limit) continue;  // no member has a result there
    for (std::uint64_t id : members_) {
      if (!std::isnan(candidates[id - 1].Cost(r))) {
        rows = std::max(rows, r + 1);
        break;
      }
    }
  }
  return rows;
}

// The first race's first test: max_configurations candidates on first_test instances, the
// options' defaults (FRaceOptions) for the fields left unset.
std::int64_t FRaceEvaluationsPerStep(const proto::EngineConfig& config) {
  const FRaceOptions defaults;
  const auto& f = config.frace();
  return std::int64_t{f.max_configurations() > 0 ? f.max_configurations() : defaults.max_configurations} *
         (f.first_test() > 0 ? f.first_test() : defaults.first_test);
}

}  // namespace shepherd::engine
