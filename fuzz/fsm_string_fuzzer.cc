// libFuzzer harness of the FSM string parser (worker/control/fsm_string.h).
// Checks: no crash or sanitizer report on any input; a rejection is InvalidArgument with a
// message starting "FSM string: "; an accepted string prints to a canonical string that
// parses back to the same machine and prints the same again (ParseFsm(PrintFsm(x)) == x).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "absl/strings/match.h"
#include "fuzz_check.h"
#include "shepherd/control/fsm_string.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto fsm = shepherd::control::ParseFsm(text);
  if (!fsm.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(fsm.status()), "%s", fsm.status().ToString().c_str());
    FUZZ_CHECK(absl::StartsWith(fsm.status().message(), "FSM string: "), "%s",
               fsm.status().ToString().c_str());
    return 0;
  }
  const std::string printed = shepherd::control::PrintFsm(*fsm);
  auto again = shepherd::control::ParseFsm(printed);
  FUZZ_CHECK(again.ok(), "printed %s: %s", printed.c_str(), again.status().ToString().c_str());
  FUZZ_CHECK(*again == *fsm, "printed %s reads back as a different machine", printed.c_str());
  const std::string reprinted = shepherd::control::PrintFsm(*again);
  FUZZ_CHECK(reprinted == printed, "%s\nprints again as\n%s", printed.c_str(), reprinted.c_str());
  // The Graphviz rendering must not crash either.
  (void)shepherd::control::FsmToDot(*fsm);
  return 0;
}
