// libFuzzer harness of the job-file parser (common/job job_spec.h: protobuf text format).
// Checks: no crash or sanitizer report; a rejection is InvalidArgument naming the source;
// for a parsed spec, ValidateJobSpec and EngineConfigForJob do not crash, and a valid spec
// survives a text-format round trip (printed text parses to an equal, still valid spec);
// every valid spec's engine is built (CreateEngineForJob, huge budgets and extreme engine
// options included): it is refused with InvalidArgument or built with a first batch within
// its budget, and an Iterated F-race plans a bounded number of instance rows.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "absl/strings/match.h"
#include "fuzz_check.h"
#include "google/protobuf/text_format.h"
#include "google/protobuf/util/message_differencer.h"
#include "shepherd/engine/frace.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/job/job_spec.h"

namespace ss = shepherd;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Protobuf's text parser logs every error through its log handler: keep the run quiet.
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto spec = ss::ParseJobSpec(text, "fuzz.txtpb");
  if (!spec.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(spec.status()), "%s", spec.status().ToString().c_str());
    FUZZ_CHECK(absl::StrContains(spec.status().message(), "fuzz.txtpb"), "%s",
               spec.status().ToString().c_str());
    return 0;
  }
  const absl::Status valid = ss::ValidateJobSpec(*spec);
  (void)shepherd::engine::EngineConfigForJob(*spec);
  if (!valid.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(valid), "%s", valid.ToString().c_str());
    return 0;
  }
  std::string printed;
  FUZZ_CHECK(google::protobuf::TextFormat::PrintToString(*spec, &printed), "print failed");
  auto again = ss::ParseJobSpec(printed, "printed.txtpb");
  FUZZ_CHECK(again.ok(), "printed spec rejected: %s\n%s", again.status().ToString().c_str(),
             printed.c_str());
  FUZZ_CHECK(google::protobuf::util::MessageDifferencer::Equals(*again, *spec),
             "printed spec reads back differently:\n%s", printed.c_str());
  FUZZ_CHECK(ss::ValidateJobSpec(*again).ok(), "printed spec no longer valid");

  auto engine = shepherd::engine::CreateEngineForJob(*spec);
  if (!engine.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(engine.status()) || absl::IsFailedPrecondition(engine.status()),
               "%s", engine.status().ToString().c_str());
    return 0;
  }
  const auto tasks = (*engine)->TakeReadyTasks();
  const shepherd::engine::Progress progress = (*engine)->GetProgress();
  FUZZ_CHECK(progress.budget <= ss::engine::kMaxBudget, "budget %lld", static_cast<long long>(progress.budget));
  FUZZ_CHECK(progress.budget_used <= progress.budget, "first batch %lld over budget %lld",
             static_cast<long long>(progress.budget_used), static_cast<long long>(progress.budget));
  FUZZ_CHECK(static_cast<std::int64_t>(tasks.size()) <= progress.budget, "batch over budget");
  if (auto race = shepherd::engine::InspectRace(**engine)) {
    FUZZ_CHECK(race->planned_rows <= (std::int64_t{1} << 18), "%lld rows planned",
               static_cast<long long>(race->planned_rows));
  }
  return 0;
}
