// `shepherd tune`: Iterated F-race (irace 3.5's algorithm) on an irace scenario with an
// external target runner, in three parts: building the run from the scenario and its flags
// (tune_setup.cc), running the race, its test phase, irace's --check and --only-test
// (tune_run.cc), and printing irace's report (tune_report.cc).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/irace/parameter_space.h"
#include "shepherd/engine/engine.h"
#include "shepherd/job.pb.h"
#include "shepherd/local/irace_scenario.h"
#include "shepherd/local/local_runner.h"
#include "shepherd/local/race_record.h"
#include "shepherd/local/recovery.h"

namespace shepherd::local {

// ---- Building ----

struct TuneSetup {
  IraceScenario scenario;
  proto::JobSpec job;  // the tuning as a job: engine::EngineConfigForJob makes its engine
  ParameterSpace space;  // the parameters file, parsed once
  std::vector<std::string> test_instances;  // empty: no test phase
  TargetRunner runner;
  int parallel = 1;
  int test_elites = 1;
  std::uint64_t seed = 0;
  bool seed_drawn = false;  // irace's seed = NA: drawn at random
  std::string log_path;     // empty: no log
  std::optional<Recovery> recovery;  // recoveryFile, read
};

// The run `scenario` describes (every setting read and checked; the files it names read).
// Error: one line naming the setting or the file and what is wrong.
absl::StatusOr<TuneSetup> BuildTune(IraceScenario scenario);

// ---- Running ----

struct TestResult {
  std::uint64_t configuration = 0;
  std::string switches;
  std::vector<double> costs;  // per test instance
  double mean = 0.0;
};

struct TuneOutcome {
  std::vector<EliteSummary> elites;  // of the last finished race, best first
  int iterations = 0;
  std::int64_t used = 0;           // the race's target-runner calls
  std::optional<engine::Design> design;  // the engine's final one (none when interrupted)
  std::vector<TestResult> tests;   // the test phase, elites in order
  bool interrupted = false;        // `stop` said so before the end
};

// The race, then the test phase (the best test_elites elites on every test instance), each
// experiment logged; the tasks the recovery file holds are answered from it. `stop` is read
// after each result; when it is true the run stops at once with the elites so far.
absl::StatusOr<TuneOutcome> RunTune(const TuneSetup& setup, const StopRequested& stop,
                                    const ProgressCallback& progress);

// The test phase of `configurations` (id, command line) on every test instance; `log` may be
// null. What RunTune ends with, and irace's --only-test.
absl::StatusOr<std::vector<TestResult>> RunTestPhase(
    const TuneSetup& setup, const std::vector<std::pair<std::uint64_t, std::string>>& configurations,
    RaceLog* log, const StopRequested& stop);

// irace --check: two configurations sampled uniformly ("testConfig1", "testConfig2") and the
// initial ones, each run once on the first instance with seed 1234567, each result printed to
// `out`. Error: the first run that failed.
absl::Status CheckTune(const TuneSetup& setup, std::FILE* out);

// irace --only-test FILE: the configurations of FILE (a configurationsFile), ids 1, 2, ... in
// its order, forbidden ones discarded with irace's warning, through the test phase.
absl::StatusOr<std::vector<TestResult>> OnlyTest(const TuneSetup& setup, const std::string& file);

// ---- Printing ----

// irace's final report (the elites, best first, then as command lines, then the test results)
// and Shepherd's summary lines; `json`: one JSON object instead.
void PrintTune(const TuneSetup& setup, const TuneOutcome& outcome, bool json, std::FILE* out);
// The test results table alone (irace's "Testing results").
void PrintTestResults(const TuneSetup& setup, const std::vector<TestResult>& tests, std::FILE* out);

}  // namespace shepherd::local
