#include "shepherd/control/shepherd_factory.h"

#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "shepherd/control/evocmy.h"
#include "shepherd/control/fsm.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/control/simple_shepherds.h"

namespace shepherd::control {
namespace {

absl::StatusOr<sim::ControllerFactory> FsmFactoryOf(std::string_view text) {
  auto fsm = ParseFsm(text);
  if (!fsm.ok()) return fsm.status();
  return FsmControllerFactory(*std::move(fsm));
}

}  // namespace

absl::StatusOr<sim::ControllerFactory> MakeShepherdFactory(std::string_view controller,
                                                           const shepherd::Scenario& scenario) {
  const std::string text = StripCommentLines(controller);
  if (text.rfind("--", 0) == 0) return FsmFactoryOf(text);
  if (text.rfind("evocmy", 0) == 0) {
    auto genome = ParseGenome(text);
    if (!genome.ok()) return genome.status();
    return EvoCmyControllerFactory(*std::move(genome));
  }
  if (text == "rwalk") return FsmFactoryOf(kRWalkFsmString);
  if (text == "still") {
    return sim::ControllerFactory([](int, std::uint64_t) -> std::unique_ptr<sim::Controller> {
      return std::make_unique<StillController>();
    });
  }
  if (text == "manual") {
    auto design = ManualDesignFor(scenario);
    if (!design.ok()) return design.status();
    return FsmFactoryOf(design->fsm_string);
  }
  std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
  return absl::InvalidArgumentError(
      absl::StrCat("shepherd controller '", shown,
                   "' is none of: an FSM string (--nstates ...), an EvoCMY genome (evocmy ...), "
                   "rwalk, still, manual"));
}

}  // namespace shepherd::control
