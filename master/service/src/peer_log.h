// Rate limit of the master's log lines about bad peer messages (malformed frames, refused
// requests, peers' error reports): a flooding peer must not flood the log too.
#pragma once

#include <cstdint>

namespace shepherd::service {

class PeerLog {
 public:
  static constexpr std::int64_t kLinesPerSecond = 20;

  // True for the first kLinesPerSecond lines of a second; counts the ones refused.
  bool Allowed() {
    if (++this_second_ <= kLinesPerSecond) return true;
    ++suppressed_;
    return false;
  }
  // Starts a new second (the caller does it once a second); returns how many lines the one
  // that ended held back.
  std::int64_t EndSecond() {
    const std::int64_t suppressed = suppressed_;
    this_second_ = 0;
    suppressed_ = 0;
    return suppressed;
  }

 private:
  std::int64_t this_second_ = 0;
  std::int64_t suppressed_ = 0;
};

}  // namespace shepherd::service
