// Time as an interface, so that tests can drive heartbeats and timeouts without sleeping.
// Thread-safe: RealClock is stateless; ManualClock guards its value.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace shepherd {

class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic time in milliseconds from an arbitrary origin.
  virtual std::int64_t NowMillis() const = 0;
};

class RealClock final : public Clock {
 public:
  std::int64_t NowMillis() const override {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

// A clock that moves only when told to.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::int64_t start_millis = 0) : now_(start_millis) {}
  std::int64_t NowMillis() const override { return now_.load(); }
  void Advance(std::int64_t millis) { now_.fetch_add(millis); }

 private:
  std::atomic<std::int64_t> now_;
};

}  // namespace shepherd
