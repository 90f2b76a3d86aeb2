// irace 3.5's scenario settings (the names, defaults and command-line flags of its
// .irace.params.def) and what `shepherd tune` does with each: one table, read by
// irace_scenario.cc and, through IraceFlags(), by the command's flags.
#pragma once

#include <string_view>

namespace shepherd::local {

enum class SettingUse {
  kPath,      // a path, read (in a scenario file relative to its folder, on the command line to here)
  kExecPath,  // a path relative to execDir (irace's logFile), read
  kInteger,   // an integer >= min, read
  kReal,      // a number in (0, 1), read
  kUnit,      // a number in [0, 1], read
  kBool,      // 0 or 1 (TRUE or FALSE in a scenario file), read
  kText,      // a quoted string, read
  kAny,       // no bearing on the algorithm or on what is run here: any value, ignored
  kDefault,   // would change the algorithm: only irace's default is accepted
};

struct IraceSetting {
  std::string_view name;
  SettingUse use;
  std::string_view irace_default;  // as R code: "0", "\"\"", "\"median\"", "0.95"
  int min = 0;                     // kInteger
  std::string_view flag;           // irace's long command-line flag ("" when it has none)
  std::string_view short_flag;     // irace's short one ("-p"), or ""
};

// The setting called `name`, or null when irace 3.5 has no such setting.
const IraceSetting* FindIraceSetting(std::string_view name);

// Every setting, in irace's order.
struct IraceSettingList {
  const IraceSetting* begin;
  const IraceSetting* end;
};
IraceSettingList IraceSettings();

}  // namespace shepherd::local
