// shepherd replay: records one episode and writes it as an animated HTML page or an SVG still.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/json/json.h"
#include "controller_arg.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/common/seeds.h"
#include "shepherd/replay/replay.h"
#include "shepherd/replay/trace.h"
#include "shepherd/common/scenario.h"

namespace shepherd::cli {
namespace {

struct ReplayOptions {
  std::string scenario;
  std::string shepherd = "rwalk";
  std::string seed = "1";
  std::string out;
  bool json = false;
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void RunReplay(const ReplayOptions& opt) {
  auto scenario = ResolveScenarioArg(opt.scenario);
  if (!scenario.ok()) ExitWithError(scenario.status());
  if (opt.seed.empty() || opt.seed.size() > 16 ||
      opt.seed.find_first_not_of("0123456789") != std::string::npos ||
      std::strtoull(opt.seed.c_str(), nullptr, 10) !=
          ClampSeedForExport(std::strtoull(opt.seed.c_str(), nullptr, 10))) {
    ExitWithError("--seed: '" + opt.seed + "' is not a seed (an integer from 0 to 2^53 - 1)");
  }
  const std::uint64_t seed = std::strtoull(opt.seed.c_str(), nullptr, 10);
  const bool html = EndsWith(opt.out, ".html") || EndsWith(opt.out, ".htm");
  if (!html && !EndsWith(opt.out, ".svg")) {
    ExitWithError("--out: '" + opt.out + "' must end in .html (animation) or .svg (still)");
  }
  auto shepherds = ResolveShepherdController(opt.shepherd, *scenario);
  if (!shepherds.ok()) ExitWithError(shepherds.status());
  // The page shows the controller without the design file's comment lines (and the file name).
  auto text = ControllerText(opt.shepherd);
  std::string label = text.ok() ? control::StripCommentLines(*text) : opt.shepherd;
  if (text.ok() && *text != opt.shepherd) label = opt.shepherd + ": " + label;
  absl::StatusOr<experiment::EpisodeTrace> trace;
  if (scenario->world) {
    sim::EpisodeSetup setup = scenario->world->setup;
    setup.groups[0].controllers = *shepherds;
    trace = experiment::RecordEpisode(setup, scenario->world->settings, seed, scenario->name, label);
  } else {
    trace = experiment::RecordEpisode(*scenario->paper, sim::SimulationSettings{}, seed, *shepherds, label);
  }
  if (!trace.ok()) ExitWithError(trace.status());
  const std::string page =
      html ? experiment::RenderReplayHtml(*trace) : experiment::RenderReplaySvg(*trace);
  std::ofstream out(opt.out, std::ios::binary);
  out << page;
  out.close();
  if (!out) ExitWithError("--out: cannot write '" + opt.out + "'");
  if (opt.json) {
    std::printf("{\"scenario\":%s,\"seed\":%s,\"score\":%s,\"cost\":%s,\"out\":%s}\n",
                json::String(scenario->name).c_str(), json::Number(seed).c_str(),
                json::Number(trace->result.score).c_str(), json::Number(trace->result.cost).c_str(),
                json::String(opt.out).c_str());
    return;
  }
  std::printf("%s seed %llu: score %s cost %s -> %s\n",
              scenario->name.c_str(), static_cast<unsigned long long>(seed),
              Exact17g(trace->result.score).c_str(), Exact17g(trace->result.cost).c_str(),
              opt.out.c_str());
}

}  // namespace

void AddReplayCommand(CLI::App& app) {
  auto opt = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Record one episode as an animated HTML page (or an SVG still of the end)");
  cmd->add_option("--scenario", opt->scenario,
                  "MISSION-SHEEP, e.g. herding-c2, or a scenario file (docs/scenarios.md)")
      ->required();
  cmd->add_option("--shepherd", opt->shepherd,
                  "the shepherds' controller: an FSM string, an EvoCMY genome line, rwalk, "
                  "still, manual, or a file holding one (designs/*.fsm, *.genome)")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "the episode's seed (0 to 2^53 - 1)")->capture_default_str();
  cmd->add_option("--out", opt->out, "FILE.html (animation) or FILE.svg (still)")->required();
  cmd->add_flag("--json", opt->json, "print the episode's result as one JSON object");
  cmd->callback([opt] { RunReplay(*opt); });
}

}  // namespace shepherd::cli
