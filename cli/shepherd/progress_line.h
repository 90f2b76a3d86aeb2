// When a long run (`shepherd design`, `shepherd tune`) prints its next progress line on stderr:
// at every new iteration, and within one every twentieth of the budget.
#pragma once

#include <algorithm>
#include <cstdint>

#include "shepherd/engine/engine.h"

namespace shepherd::cli {

class ProgressLine {
 public:
  // True when `p` deserves a line (and remembers it as the last one printed).
  bool Due(const engine::Progress& p) {
    if (p.iteration == last_iteration_ &&
        p.results - last_reported_ < std::max<std::int64_t>(1, p.budget / 20)) {
      return false;
    }
    last_iteration_ = p.iteration;
    last_reported_ = p.results;
    return true;
  }

 private:
  int last_iteration_ = -1;
  std::int64_t last_reported_ = 0;
};

}  // namespace shepherd::cli
