// irace 3.5's scenario settings (the names and defaults of its defaultScenario()) and what
// `shepherd tune` does with each: one table, read by irace_scenario.cc.
#pragma once

#include <string_view>

namespace shepherd::local {

enum class SettingUse {
  kPath,     // a quoted path, read (relative to the scenario file)
  kInteger,  // an integer >= min, read
  kReal,     // a number in (0, 1), read
  kAny,      // no bearing on the algorithm or on what is run here: any value, ignored
  kDefault,  // would change the algorithm: only irace's default is accepted
};

struct IraceSetting {
  std::string_view name;
  SettingUse use;
  std::string_view irace_default;  // as R code: "0", "\"\"", "\"median\"", "0.95"
  int min = 0;                     // kInteger
};

// The setting called `name`, or null when irace 3.5 has no such setting.
const IraceSetting* FindIraceSetting(std::string_view name);

}  // namespace shepherd::local
