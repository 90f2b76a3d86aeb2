#include "shepherd/control/manual_designs.h"

#include "absl/strings/str_cat.h"
#include "embedded_configs.h"
#include "shepherd/control/fsm_string.h"

namespace shepherd::control {
namespace {

std::string_view TrimView(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// Calls f(line, is_comment) for each non-empty line; comments without their '#'.
template <typename F>
void ForEachLine(std::string_view text, F f) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = TrimView(text.substr(start, end - start));
    start = end + 1;
    if (line.empty()) continue;
    if (line.front() == '#') {
      f(TrimView(line.substr(1)), true);
    } else {
      f(line, false);
    }
  }
}

}  // namespace

std::string StripCommentLines(std::string_view text) {
  std::string out;
  ForEachLine(text, [&](std::string_view line, bool comment) {
    if (comment) return;
    if (!out.empty()) out += ' ';
    out += line;
  });
  return out;
}

absl::StatusOr<ManualDesign> ParseManualDesignText(std::string_view scenario,
                                                   std::string_view text) {
  ManualDesign design;
  design.scenario = std::string(scenario);
  ForEachLine(text, [&](std::string_view line, bool comment) {
    if (!comment) return;
    if (!design.idea.empty()) design.idea += ' ';
    design.idea += line;
  });
  auto fsm = ParseFsm(StripCommentLines(text));
  if (!fsm.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("manual design ", std::string(scenario), ": ", fsm.status().message()));
  }
  design.fsm_string = PrintFsm(*fsm);
  return design;
}

absl::StatusOr<ManualDesign> ManualDesignFor(const shepherd::Scenario& scenario) {
  const std::string name = shepherd::ScenarioName(scenario);
  for (const auto& [key, text] : EmbeddedManualDesigns()) {
    if (key == name) return ParseManualDesignText(key, text);
  }
  return absl::NotFoundError(absl::StrCat("no manual design for scenario ", name,
                                          " (configs/manual/", name, ".fsm)"));
}

std::vector<ManualDesign> AllManualDesigns() {
  std::vector<ManualDesign> out;
  for (const auto& [key, text] : EmbeddedManualDesigns()) {
    auto d = ParseManualDesignText(key, text);
    if (d.ok()) out.push_back(*std::move(d));
  }
  return out;
}

}  // namespace shepherd::control
