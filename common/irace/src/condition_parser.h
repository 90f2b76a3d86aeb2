// The parser of irace's expression language (condition.h). Private to shepherd_irace.
#pragma once

#include <memory>
#include <string_view>

#include "absl/status/statusor.h"
#include "condition.h"

namespace shepherd::irace {

// Parses one expression (R's precedence, from loosest to tightest: | ||, & &&, !,
// comparisons, + -, * /, %in% %%, unary minus, calls and atoms). Variables stay names until
// Condition::Resolve. Errors say what is wrong, without position.
absl::StatusOr<std::unique_ptr<Condition>> ParseCondition(std::string_view text);

}  // namespace shepherd::irace
