// One race of Iterated F-race (irace 3.5's race(), as race.R keeps it apart from irace.R's
// iterations): the members evaluated instance after instance, the elimination test after
// each step, and the elites when the race ends. Elitist, Friedman test, no capping.
//
// A Race never evaluates anything itself: NextStep() says which members the step needs, the
// caller stores their costs in the candidates and calls FinishStep(). It is a pure function
// of the candidates' costs, so replaying the same results replays the same race.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "shepherd/irace/parameter_space.h"
#include "shepherd/common/statistics.h"

namespace shepherd::engine {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Iterated F-race's options (irace's defaults; FRaceEngine::Init derives them from the job).
struct FRaceOptions {
  int iterations = 0;  // 0: derived, and more are added while budget is left
  int min_survivors = 0;
  int first_test = 5;
  int each_test = 1;
  int mu = 5;
  double confidence = 0.95;
  int elitist_new_instances = 1;
  int elitist_limit = 2;  // 0: no limit
  int max_configurations = 1024;
  double soft_restart_threshold = 1e-4;  // 10^-digits
  bool soft_restart = true;
  int nb_configurations = 0;  // 0: derived from each iteration's budget (irace's nbConfigurations)
  bool deterministic = false;  // each instance once, with one seed
  bool sample_instances = true;  // instances in a random order (irace's sampleInstances)
};

// A configuration of the run and its results. Ids are 1, 2, ... in order of creation, so a
// candidate with id i is candidates[i - 1].
struct Candidate {
  std::uint64_t id = 0;
  Configuration config;
  std::uint64_t parent = 0;  // 0: sampled uniformly
  // Its command line (ParameterSpace::ToCommandLine of config), formatted once when it is
  // created: every task and BestDesign hand out this text (a few hundred bytes a candidate,
  // less than its costs and config).
  std::string controller;
  std::vector<double> costs;  // per global instance row, NaN where not evaluated
  double Cost(int row) const {
    return row < static_cast<int>(costs.size()) ? costs[row] : kNaN;
  }
};

class Race {
 public:
  Race() = default;
  // A race among `members` (candidate ids, elites first) over the global instance rows
  // `instances` in race order, with at most `budget` evaluations. `old_instances` is the
  // number of rows seen before this race; an elite's stored results on the race's rows
  // protect it from elimination until the race has reached them.
  Race(std::vector<std::uint64_t> members, std::vector<int> instances, std::int64_t budget,
       int old_instances, const std::vector<Candidate>& candidates);

  // Moves to the next step and returns the members (positions in members()) to evaluate on
  // current_row(); nullopt when the race is over. Steps where every alive member already
  // has a result are passed over.
  std::optional<std::vector<int>> NextStep(const FRaceOptions& options,
                                           const std::vector<Candidate>& candidates);
  // The `evaluated` results of the step are stored in the candidates: test and eliminate.
  void FinishStep(std::int64_t evaluated, const FRaceOptions& options,
                  const std::vector<Candidate>& candidates);

  // When the race is over: its elites, best first (irace's extractElites), and one past the
  // last global row on which some member has a result.
  std::vector<std::uint64_t> Elites(const FRaceOptions& options,
                                    const std::vector<Candidate>& candidates) const;
  int RowsWithResults(const std::vector<Candidate>& candidates) const;

  const std::vector<std::uint64_t>& members() const { return members_; }
  const std::vector<bool>& alive() const { return alive_; }
  // Per member: stored results it has not yet reached (> 0: it cannot be dropped).
  const std::vector<int>& protected_steps() const { return is_elite_; }
  int step() const { return task_ + 1; }  // 1-based (irace's current.task); 0 before the first
  int current_row() const { return instances_[task_]; }
  std::int64_t used() const { return used_; }

 private:
  // One past the last global row some member has a cost slot for: no later row holds a result.
  int ResultRows(const std::vector<Candidate>& candidates) const;
  bool AnyElite() const;
  bool AllEliteInstancesEvaluated(const std::vector<Candidate>& candidates) const;
  void DecrementElites(const std::vector<int>& executed);
  std::vector<int> AliveMembers() const;
  void AliveMembers(std::vector<int>& alive) const;  // into `alive`, reusing its capacity
  std::vector<double> OverallRanks(const std::vector<int>& members,
                                   const std::vector<Candidate>& candidates) const;

  std::vector<std::uint64_t> members_;
  std::vector<bool> alive_;
  std::vector<int> is_elite_;   // stored results an elite has not yet reached
  std::vector<int> instances_;  // global rows in race order
  int task_ = -1;               // index of the current step in `instances_`
  std::int64_t max_experiments_ = 0;
  std::int64_t used_ = 0;
  int no_elimination_ = 0;
  int old_instances_ = 0;              // rows seen before this race
  std::vector<int> executing_elites_;  // members evaluated at this step that were elites
  // FinishStep's Friedman test so far: the rows 0..friedman_.rows()-1 of friedman_members_.
  FriedmanSums friedman_;
  std::vector<int> friedman_members_;
  std::vector<double> test_row_;     // scratch
  std::vector<int> alive_scratch_;   // NextStep's and FinishStep's alive members (scratch)
};

}  // namespace shepherd::engine
