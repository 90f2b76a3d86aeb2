// shepherd simulate: runs 120 s episodes of a scenario and prints their score and cost.
#include <cerrno>
#include <cinttypes>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>
#include <string_view>

#include "absl/status/statusor.h"
#include "cli_util.h"
#include "absl/strings/str_cat.h"
#include "commands.h"
#include "shepherd/common/statistics.h"
#include "shepherd/json/json.h"
#include "controller_arg.h"
#include "scenario_arg.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/common/seeds.h"
#include "shepherd/control/sheep.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/control/simple_shepherds.h"
#include "shepherd/sim/episode.h"
#include "shepherd/common/scenario.h"

namespace shepherd::cli {
namespace {

// A seed: a decimal integer in [0, 2^53) (seeds.h: seeds survive JSON and R exactly).
absl::StatusOr<std::uint64_t> ParseSeed(std::string_view text, std::string_view flag) {
  const std::string s(text);
  auto bad = [&] {
    return absl::InvalidArgumentError(std::string(flag) + ": '" + s +
                                      "' is not a seed (an integer from 0 to 2^53 - 1)");
  };
  if (s.empty() || s.size() > 16 || s.find_first_not_of("0123456789") != std::string::npos) {
    return bad();
  }
  const std::uint64_t value = std::strtoull(s.c_str(), nullptr, 10);
  if (value != ClampSeedForExport(value)) return bad();
  return value;
}

struct SeedRange {
  std::uint64_t first = 0, last = 0;
};

absl::StatusOr<SeedRange> ParseSeedRange(std::string_view text) {
  const auto dash = text.find('-');
  if (dash == std::string_view::npos) {
    return absl::InvalidArgumentError("--seeds: '" + std::string(text) + "' is not A-B, e.g. 1-10");
  }
  auto first = ParseSeed(text.substr(0, dash), "--seeds");
  if (!first.ok()) return first.status();
  auto last = ParseSeed(text.substr(dash + 1), "--seeds");
  if (!last.ok()) return last.status();
  if (*last < *first) {
    return absl::InvalidArgumentError("--seeds: '" + std::string(text) + "' ends before it starts");
  }
  return SeedRange{*first, *last};
}

// --seeds ends with the episodes' mean, median and quartiles (R's quantile, type 7): a text
// line, or with --json a last object {"summary":{"episodes":N,"score":{...},"cost":{...}}}.
void PrintSummary(const std::vector<double>& scores, const std::vector<double>& costs, bool as_json) {
  auto stats = [](const std::vector<double>& x) {
    double mean = 0;
    for (double v : x) mean += v / static_cast<double>(x.size());
    return std::array<double, 4>{mean, Quantile(x, 0.5), Quantile(x, 0.25), Quantile(x, 0.75)};
  };
  const auto s = stats(scores), c = stats(costs);
  if (as_json) {
    auto object = [](const std::array<double, 4>& v) {
      return absl::StrCat("{\"mean\":", json::Number(v[0]), ",\"median\":", json::Number(v[1]),
                          ",\"q1\":", json::Number(v[2]), ",\"q3\":", json::Number(v[3]), "}");
    };
    std::printf("{\"summary\":{\"episodes\":%zu,\"score\":%s,\"cost\":%s}}\n", scores.size(),
                object(s).c_str(), object(c).c_str());
    return;
  }
  std::printf("summary of %zu episodes: score mean %.6g median %.6g quartiles %.6g %.6g; "
              "cost mean %.6g median %.6g quartiles %.6g %.6g\n",
              scores.size(), s[0], s[1], s[2], s[3], c[0], c[1], c[2], c[3]);
}

const char* RoleName(sim::Role r) { return r == sim::Role::kShepherd ? "shepherd" : "sheep"; }

const char* LedName(sim::Led led) {
  switch (led) {
    case sim::Led::kOff: return "off";
    case sim::Led::kCyan: return "cyan";
    case sim::Led::kMagenta: return "magenta";
    case sim::Led::kYellow: return "yellow";
  }
  return "?";
}

// CSV rows seed,step,robot,role,x,y,heading,led; Exact17g keeps every double exact.
class TraceWriter final : public sim::EpisodeObserver {
 public:
  explicit TraceWriter(std::FILE* file) : file_(file) {
    std::fputs("seed,step,robot,role,x,y,heading,led\n", file_);
  }
  void set_seed(std::uint64_t seed) { seed_ = seed; }
  void OnStep(int step, std::span<const sim::RobotSnapshot> robots) override {
    for (const sim::RobotSnapshot& r : robots) {
      std::fprintf(file_, "%" PRIu64 ",%d,%d,%s,%s,%s,%s,%s\n", seed_, step, r.id,
                   RoleName(r.role), Exact17g(r.x).c_str(), Exact17g(r.y).c_str(),
                   Exact17g(r.heading).c_str(), LedName(r.led));
    }
  }

 private:
  std::FILE* file_;
  std::uint64_t seed_ = 0;
};

struct SimulateOptions {
  std::string scenario;
  std::string seed;
  std::string seeds;
  std::string shepherd = "rwalk";
  std::string trace;
  bool json = false;
};

void RunSimulate(const SimulateOptions& opt) {
  auto scenario = ResolveScenarioArg(opt.scenario);
  if (!scenario.ok()) ExitWithError(scenario.status());
  if (opt.seed.empty() == opt.seeds.empty()) ExitWithError("give exactly one of --seed N or --seeds A-B");
  SeedRange range;
  if (!opt.seed.empty()) {
    auto seed = ParseSeed(opt.seed, "--seed");
    if (!seed.ok()) ExitWithError(seed.status());
    range = {*seed, *seed};
  } else {
    auto parsed = ParseSeedRange(opt.seeds);
    if (!parsed.ok()) ExitWithError(parsed.status());
    range = *parsed;
  }
  auto shepherds = ResolveShepherdController(opt.shepherd, *scenario);
  if (!shepherds.ok()) ExitWithError(shepherds.status());
  // A file's world, or the paper's scenario of that name.
  sim::EpisodeSetup setup;
  if (scenario->world) {
    setup = scenario->world->setup;
    setup.groups[0].controllers = *shepherds;
  }

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace_file(nullptr, &std::fclose);
  std::unique_ptr<TraceWriter> trace;
  if (!opt.trace.empty()) {
    trace_file.reset(std::fopen(opt.trace.c_str(), "w"));
    if (!trace_file) {
      ExitWithError("--trace: cannot write '" + opt.trace + "': " + std::strerror(errno));
    }
    trace = std::make_unique<TraceWriter>(trace_file.get());
  }

  const sim::SimulationSettings settings;
  const std::string& name = scenario->name;
  const std::string shepherd_json = json::String(opt.shepherd);
  // The paper's scenarios name their mission and sheep; another scenario has neither.
  const std::string paper_json =
      scenario->paper ? absl::StrCat(",\"mission\":\"", std::string(shepherd::MissionName(scenario->paper->mission)),
                                     "\",\"sheep\":\"", std::string(shepherd::SheepKindName(scenario->paper->sheep)), "\"")
                      : std::string();
  std::vector<double> scores, costs;
  for (std::uint64_t seed = range.first;; ++seed) {
    if (trace) trace->set_seed(seed);
    auto result =
        scenario->world
            ? sim::RunEpisode(setup, scenario->world->settings, seed, trace.get())
            : sim::RunEpisode(*scenario->paper, settings, seed, *shepherds,
                              control::SheepFactory(scenario->paper->sheep), trace.get());
    if (!result.ok()) ExitWithError(result.status());
    if (opt.json) {
      std::printf(
          "{\"scenario\":%s%s,\"shepherd\":%s,"
          "\"seed\":%" PRIu64 ",\"score\":%s,\"cost\":%s}\n",
          json::String(name).c_str(), paper_json.c_str(), shepherd_json.c_str(), seed,
          Exact17g(result->score).c_str(), Exact17g(result->cost).c_str());
    } else {
      std::printf("%s seed %" PRIu64 ": score %s cost %s\n", name.c_str(), seed,
                  Exact17g(result->score).c_str(), Exact17g(result->cost).c_str());
    }
    scores.push_back(result->score);
    costs.push_back(result->cost);
    if (seed == range.last) break;
  }
  if (!opt.seeds.empty()) PrintSummary(scores, costs, opt.json);
  if (trace_file && std::fflush(trace_file.get()) != 0) {
    ExitWithError("--trace: cannot write '" + opt.trace + "'");
  }
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run 120 s episodes of a scenario and print their score and cost");
  cmd->add_option("--scenario", opt->scenario,
                  "MISSION-SHEEP, e.g. herding-c2, or a scenario file (docs/scenarios.md)")
      ->required();
  cmd->add_option("--seed", opt->seed, "the episode's seed (0 to 2^53 - 1)");
  cmd->add_option("--seeds", opt->seeds, "a range of seeds A-B, one episode each");
  cmd->add_option("--shepherd", opt->shepherd,
                  "the shepherds' controller: an FSM string, a file (FSM string or genome), "
                  "rwalk, still or manual")
      ->capture_default_str();
  cmd->add_option("--trace", opt->trace,
                  "write every control step to this CSV file "
                  "(seed,step,robot,role,x,y,heading,led)");
  cmd->add_flag("--json", opt->json, "print one JSON object per episode");
  cmd->callback([opt] { RunSimulate(*opt); });
}

}  // namespace shepherd::cli
