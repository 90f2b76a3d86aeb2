// shepherd evaluate: an irace 3.x target runner.
//
//   shepherd evaluate [--control-steps N] CONFIG_ID INSTANCE_ID SEED INSTANCE [BOUND] SWITCHES...
//
// CONFIG_ID and INSTANCE_ID are whatever irace passes (numbers in a race, "testConfig1" under
// `irace --check`, "1t" in its test phase) and are only echoed in errors; BOUND, a number that
// irace passes before the switches when boundMax is set, is read and ignored. INSTANCE names the
// scenario ("herding-c2", or a path whose file name is one, so that irace's trainInstancesDir
// may be used), or is a scenario file (*.txtpb, docs/scenarios.md); SEED is the episode's seed;
// SWITCHES are the
// configuration's irace command line, which for configs/pistacchio/parameters.txt is the
// FSM string (an EvoCMY genome, rwalk, still or manual are accepted too). Prints the cost
// alone on stdout (irace minimises it) and exits 0; on any bad input prints one line on
// stderr and exits 1.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "commands.h"
#include "shepherd/command_line/command_line.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/eval/scenario_world.h"
#include "shepherd/common/scenario.h"
#include "shepherd/job/scenario_spec.h"

namespace shepherd::cli {
namespace {

// One line on stderr and exit code 1 (the convention of every subcommand, see commands.h):
// CLI::RuntimeError carries the code out through main()'s app.exit().
[[noreturn]] void Fail(std::string message) {
  for (char& c : message) {
    if (c == '\n') c = ' ';
  }
  std::fprintf(stderr, "shepherd: %s\n", message.c_str());
  std::fflush(stderr);
  throw CLI::RuntimeError(1);
}

[[noreturn]] void Fail(const absl::Status& status) { Fail(std::string(status.message())); }

struct EvaluateOptions {
  int control_steps = 0;  // 0: the default (SPEC 1's 1200)
};

// The scenario an irace instance names: its file name without directories or extension.
absl::StatusOr<shepherd::Scenario> ScenarioOfInstance(const std::string& instance) {
  std::string name = instance;
  if (const auto slash = name.find_last_of('/'); slash != std::string::npos) {
    name = name.substr(slash + 1);
  }
  if (const auto dot = name.find('.'); dot != std::string::npos) name = name.substr(0, dot);
  auto scenario = shepherd::ParseScenario(name);
  if (!scenario.ok()) {
    return absl::InvalidArgumentError("INSTANCE '" + instance +
                                      "': " + std::string(scenario.status().message()));
  }
  return scenario;
}

absl::StatusOr<std::uint64_t> ParseIraceSeed(const std::string& text) {
  if (text.empty() || text.size() > 16 || text.find_first_not_of("0123456789") != std::string::npos) {
    return absl::InvalidArgumentError("SEED '" + text + "' is not a non-negative integer");
  }
  return std::strtoull(text.c_str(), nullptr, 10);
}

bool IsNumber(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

void RunEvaluate(const EvaluateOptions& opt, const std::vector<std::string>& args) {
  if (args.size() < 5) {
    Fail(
        "usage: shepherd evaluate CONFIG_ID INSTANCE_ID SEED INSTANCE SWITCHES... (got " +
        std::to_string(args.size()) + " arguments)");
  }
  // irace's ids are opaque tokens: numbers in a race, "testConfigN" under --check, "Nt" (or a
  // name of its testInstances) in the test phase. It never sends an empty one.
  for (const auto& [index, what] : {std::pair<size_t, const char*>{0, "CONFIG_ID"},
                                    std::pair<size_t, const char*>{1, "INSTANCE_ID"}}) {
    if (args[index].empty()) Fail(std::string(what) + " is empty (irace passes a non-empty id)");
  }
  auto seed = ParseIraceSeed(args[2]);
  if (!seed.ok()) Fail(seed.status());
  eval::EvaluationRequest request;
  const std::string& instance = args[3];
  if (IsScenarioPath(instance) && instance.ends_with(".txtpb") && std::filesystem::is_regular_file(instance)) {
    auto source = ReadScenarioArg(instance);
    if (!source.ok()) Fail("INSTANCE: " + std::string(source.status().message()));
    proto::SimulationSettings simulation;
    if (opt.control_steps > 0) simulation.set_control_steps(opt.control_steps);
    auto world = eval::LoadScenarioWorld(source->text, instance, simulation);
    if (!world.ok()) Fail("INSTANCE: " + std::string(world.status().message()));
    request.world = *std::move(world);
  } else {
    auto scenario = ScenarioOfInstance(instance);
    if (!scenario.ok()) Fail(scenario.status());
    request.scenario = *scenario;
  }
  // With boundMax set irace passes the bound before the switches; no controller begins with a
  // number, so a number there is the bound (the episode's length is its own, so it is unused).
  size_t first_switch = 4;
  if (IsNumber(args[4]) && args.size() > 5) first_switch = 5;
  std::string controller;
  for (size_t i = first_switch; i < args.size(); ++i) {
    if (!controller.empty()) controller += ' ';
    controller += args[i];
  }
  request.controller = controller;
  request.seed = *seed;
  if (opt.control_steps > 0) request.settings.control_steps = opt.control_steps;
  auto outcome = eval::Evaluate(request);
  if (!outcome.ok()) {
    Fail("configuration " + args[0] + ": " + std::string(outcome.status().message()));
  }
  std::printf("%s\n", Exact17g(outcome->cost).c_str());
  std::fflush(stdout);
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto opt = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "irace target runner: CONFIG_ID INSTANCE_ID SEED INSTANCE [BOUND] SWITCHES... -> the cost "
      "on stdout (the ids are irace's: 12, 3t, testConfig1; INSTANCE names the scenario or is a "
      "scenario file; SWITCHES are the FSM string)");
  cmd->add_option("--control-steps", opt->control_steps,
                  "episode length in control steps (default 1200 = 120 s); give it before "
                  "CONFIG_ID")
      ->check(command_line::IntegerRange(1, 1000000));
  // Everything from the first positional argument on is irace's, switches included.
  cmd->prefix_command();
  cmd->callback([opt, cmd] { RunEvaluate(*opt, cmd->remaining()); });
}

}  // namespace shepherd::cli
