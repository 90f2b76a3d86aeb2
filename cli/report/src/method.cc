#include "shepherd/report/method.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace shepherd::experiment {

std::string MethodName(Method m) {
  switch (m) {
    case Method::kRWalk: return "rwalk";
    case Method::kManual: return "manual";
    case Method::kEvoCmy: return "evocmy";
    case Method::kPistacchio: break;
  }
  return "pistacchio";
}

std::string MethodLabel(Method m) {
  switch (m) {
    case Method::kRWalk: return "R-Walk";
    case Method::kManual: return "Manual";
    case Method::kEvoCmy: return "EvoCMY";
    case Method::kPistacchio: break;
  }
  return "Pistacchio";
}

std::vector<Method> AllMethods() {
  return {Method::kRWalk, Method::kManual, Method::kEvoCmy, Method::kPistacchio};
}

absl::StatusOr<Method> ParseMethod(std::string_view name) {
  for (Method m : AllMethods()) {
    if (MethodName(m) == name) return m;
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "method '", std::string(name), "' is none of pistacchio, evocmy, manual, rwalk"));
}

bool IsAutomatic(Method m) { return m == Method::kEvoCmy || m == Method::kPistacchio; }

}  // namespace shepherd::experiment
