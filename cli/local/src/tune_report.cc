// `shepherd tune`, printing: irace's final report, or one JSON object.
#include <cinttypes>
#include <string>

#include "absl/strings/str_cat.h"
#include "shepherd/json/json.h"
#include "shepherd/local/tune.h"

namespace shepherd::local {
namespace {

void PrintJson(const TuneSetup& setup, const TuneOutcome& o, std::FILE* out) {
  std::string text = "{\"elites\":[";
  for (std::size_t i = 0; i < o.elites.size(); ++i) {
    const EliteSummary& e = o.elites[i];
    absl::StrAppend(&text, i ? "," : "", "{\"configuration\":", e.configuration,
                    ",\"mean_cost\":", json::Number(e.mean_cost), ",\"instances\":", e.instances,
                    ",\"switches\":", json::String(e.switches), "}");
  }
  std::int64_t test_runs = 0;
  for (const TestResult& t : o.tests) test_runs += static_cast<std::int64_t>(t.costs.size());
  absl::StrAppend(&text, "],\"iterations\":", o.iterations, ",\"runs_used\":", o.used,
                  ",\"budget\":", setup.job.budget(), ",\"seed\":", setup.seed,
                  ",\"test_runs\":", test_runs, ",\"interrupted\":", o.interrupted ? "true" : "false",
                  ",\"test\":[");
  for (std::size_t i = 0; i < o.tests.size(); ++i) {
    absl::StrAppend(&text, i ? "," : "", "{\"configuration\":", o.tests[i].configuration,
                    ",\"mean_cost\":", json::Number(o.tests[i].mean), ",\"costs\":[");
    for (std::size_t k = 0; k < o.tests[i].costs.size(); ++k) {
      absl::StrAppend(&text, k ? "," : "", json::Number(o.tests[i].costs[k]));
    }
    text += "]}";
  }
  std::fprintf(out, "%s]}\n", text.c_str());
}

}  // namespace

void PrintTestResults(const TuneSetup& setup, const std::vector<TestResult>& tests, std::FILE* out) {
  std::fprintf(out, "# Testing of elite configurations: %zu\n# Testing results (column number is "
               "configuration ID):\n   ", tests.size());
  for (const TestResult& t : tests) std::fprintf(out, " %14" PRIu64, t.configuration);
  std::fprintf(out, "\n");
  for (std::size_t i = 0; i < setup.test_instances.size(); ++i) {
    std::fprintf(out, "%-3s", (std::to_string(i + 1) + "t").c_str());
    for (const TestResult& t : tests) std::fprintf(out, " %14.10g", t.costs[i]);
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "%-3s", "mean");
  for (const TestResult& t : tests) std::fprintf(out, " %14.10g", t.mean);
  std::fprintf(out, "\n");
}

void PrintTune(const TuneSetup& setup, const TuneOutcome& o, bool json, std::FILE* out) {
  if (json) return PrintJson(setup, o, out);
  const std::int64_t budget = setup.job.budget();
  // irace's final report: the elites, best first, then as command lines.
  if (!o.elites.empty()) {
    std::fprintf(out, "Best-so-far configuration: %" PRIu64 " mean value: %.10g\n",
                 o.elites[0].configuration, o.elites[0].mean_cost);
  }
  std::fprintf(out, "# Iterations: %d\n# experimentsUsedSoFar: %" PRId64 "\n# remainingBudget: %" PRId64 "\n",
               o.iterations, o.used, budget - o.used);
  std::fprintf(out, "# Best configurations (first number is the configuration ID; listed from best to "
               "worst according to the sum of ranks):\n");
  std::fprintf(out, "%8s %16s %9s\n", ".ID.", "mean value", "instances");
  for (const EliteSummary& e : o.elites) {
    std::fprintf(out, "%8" PRIu64 " %16.10g %9d\n", e.configuration, e.mean_cost, e.instances);
  }
  std::fprintf(out, "# Best configurations as commandlines (first number is the configuration ID; same "
               "order as above):\n");
  for (const EliteSummary& e : o.elites) {
    std::fprintf(out, "%" PRIu64 "  %s\n", e.configuration, e.switches.c_str());
  }
  if (!o.tests.empty()) PrintTestResults(setup, o.tests, out);
  std::int64_t test_runs = 0;
  for (const TestResult& t : o.tests) test_runs += static_cast<std::int64_t>(t.costs.size());
  if (o.design) {
    std::fprintf(out, "configuration: %" PRIu64 "\n", o.design->candidate);
    std::fprintf(out, "mean cost: %.10g (%d runs)\n", o.design->estimated_cost, o.design->evaluations);
  }
  std::fprintf(out, "runs used: %" PRId64 " of %" PRId64 "\n", o.used, budget);
  std::fprintf(out, "seed: %" PRIu64 "\n", setup.seed);
  if (test_runs > 0) std::fprintf(out, "test runs: %" PRId64 " (not counted in the budget)\n", test_runs);
  if (o.design) std::fprintf(out, "controller: %s\n", o.design->controller.c_str());
}

}  // namespace shepherd::local
