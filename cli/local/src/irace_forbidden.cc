#include "shepherd/local/irace_forbidden.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/irace/forbidden.h"

namespace shepherd::local {

absl::StatusOr<std::vector<std::string>> ReadIraceForbidden(const std::string& path,
                                                            const ParameterSpace& space) {
  auto text = ReadBoundedFile(path, "forbiddenFile");
  if (!text.ok()) return text.status();
  auto expressions = ForbiddenConfigurations::ReadFile(*text, space);
  if (!expressions.ok()) {
    // "line N: what" (ForbiddenConfigurations::ReadFile) -> "PATH:N: what".
    std::string what(expressions.status().message());
    if (what.starts_with("line ")) what.erase(0, 5);
    return absl::InvalidArgumentError(absl::StrCat(path, ":", what));
  }
  return expressions;
}

absl::StatusOr<int> DropForbiddenConfigurations(std::vector<std::string>& configurations,
                                                const std::vector<std::string>& forbidden,
                                                const ParameterSpace& space) {
  auto rules = ForbiddenConfigurations::Parse(forbidden, space);
  if (!rules.ok()) return rules.status();
  std::vector<std::string> kept;
  for (std::string& line : configurations) {
    auto c = space.FromCommandLine(line);
    if (!c.ok()) return c.status();
    if (!rules->Forbids(space, *c)) kept.push_back(std::move(line));
  }
  const int dropped = static_cast<int>(configurations.size() - kept.size());
  configurations.swap(kept);
  return dropped;
}

}  // namespace shepherd::local
