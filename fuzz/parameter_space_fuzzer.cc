// libFuzzer harness of the irace parameters-file parser (common/parameter_space.h).
// Checks: no crash or sanitizer report; a rejection is InvalidArgument; an accepted space
// writes irace text that parses to a space with the same parameters (names, switches, types,
// values, conditions) and writes the same text again; for each parameter, activity, bounds
// and rounding on an all-inactive configuration do not crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "shepherd/irace/parameter_space.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // parameters files are small; keep each run fast
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto space = shepherd::ParameterSpace::ParseIrace(text);
  if (!space.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(space.status()), "%s", space.status().ToString().c_str());
    return 0;
  }
  const std::string written = space->ToIrace();
  auto again = shepherd::ParameterSpace::ParseIrace(written);
  FUZZ_CHECK(again.ok(), "written space rejected: %s\n%s", again.status().ToString().c_str(),
             written.c_str());
  FUZZ_CHECK(again->size() == space->size(), "%d parameters read back as %d", space->size(),
             again->size());
  for (int i = 0; i < space->size(); ++i) {
    const shepherd::Parameter& a = space->parameters()[i];
    const shepherd::Parameter& b = again->parameters()[i];
    FUZZ_CHECK(a.name == b.name && a.switch_text == b.switch_text && a.type == b.type &&
                   a.values == b.values && a.condition_text == b.condition_text &&
                   a.fixed == b.fixed,
               "parameter %d (%s) differs after a round trip:\n%s", i, a.name.c_str(),
               written.c_str());
  }
  FUZZ_CHECK(again->ToIrace() == written, "writes differently the second time:\n%s",
             written.c_str());
  shepherd::Configuration config(space->size(), shepherd::kInactive);
  for (int i = 0; i < space->size(); ++i) {
    (void)space->IsActive(i, config);
    (void)space->Lower(i, config);
    (void)space->Upper(i, config);
    (void)space->Round(i, 0.5);
  }
  (void)space->Validate(config);
  return 0;
}
