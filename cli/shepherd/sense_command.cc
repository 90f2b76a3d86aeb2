// shepherd sense: a hand-placed scene's noise-free sensor readings, or its robots' poses tick by
// tick under fixed wheel speeds (the model check of docs/simulator.md; cli/sense does the work).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/sense/scene.h"

namespace shepherd::cli {
namespace {

struct SenseOptions {
  std::string scene;
  int steps = 0;
  std::string wheels;
  bool json = false;
};

// "L,R" in cm/s -> m/s. Range checks are DriveScene's.
bool ParseWheels(const std::string& text, double& left, double& right) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) return false;
  const std::string l = text.substr(0, comma), r = text.substr(comma + 1);
  char* end = nullptr;
  left = std::strtod(l.c_str(), &end);
  if (l.empty() || *end != '\0') return false;
  right = std::strtod(r.c_str(), &end);
  if (r.empty() || *end != '\0') return false;
  left /= 100.0;
  right /= 100.0;
  return true;
}

void RunSense(const SenseOptions& opt) {
  auto scene = sense::LoadSceneFile(opt.scene);
  if (!scene.ok()) ExitWithError(scene.status());
  if ((opt.steps != 0) != !opt.wheels.empty()) ExitWithError("give --steps N and --wheels L,R together");
  if (opt.steps == 0) {
    auto robots = sense::SenseScene(*scene);
    if (!robots.ok()) ExitWithError(robots.status());
    std::fputs((opt.json ? sense::SenseJson(*robots) : sense::SenseText(*robots)).c_str(), stdout);
    return;
  }
  double left = 0.0, right = 0.0;
  if (!ParseWheels(opt.wheels, left, right)) {
    ExitWithError("--wheels: '" + opt.wheels + "' is not L,R in cm/s, e.g. 12,-12");
  }
  auto poses = sense::DriveScene(*scene, opt.steps, left, right);
  if (!poses.ok()) ExitWithError("--" + std::string(poses.status().message()));
  std::fputs((opt.json ? sense::PosesJson(*poses) : sense::PosesText(*poses)).c_str(), stdout);
}

}  // namespace

void AddSenseCommand(CLI::App& app) {
  auto opt = std::make_shared<SenseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sense",
      "Print a hand-placed scene's noise-free sensor readings (proximity, P, ground, camera "
      "and its blobs), or with --steps/--wheels every robot's pose each tick");
  cmd->add_option("--scene", opt->scene,
                  "the scene: a protobuf text file (proto/shepherd/scene.proto, e.g. "
                  "configs/scenes/example.txtpb)")
      ->required();
  cmd->add_option("--steps", opt->steps, "drive N ticks of 0.1 s from rest and print the poses");
  cmd->add_option("--wheels", opt->wheels,
                  "every robot's left,right wheel targets in cm/s (each in [-12, 12]) for --steps");
  cmd->add_flag("--json", opt->json, "print one JSON object");
  cmd->callback([opt] { RunSense(*opt); });
}

}  // namespace shepherd::cli
