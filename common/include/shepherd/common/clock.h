// Time as an interface, so that tests can drive heartbeats and timeouts without sleeping: code
// that reads time takes a `const Clock&` (SystemClock() in production, a ManualClock in tests).
// Thread-safe: RealClock is stateless; ManualClock guards its value.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace shepherd {

class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic time in milliseconds from an arbitrary origin: for intervals and deadlines.
  virtual std::int64_t NowMillis() const = 0;
  // Wall-clock time in milliseconds since the Unix epoch: for timestamps people read or store.
  // May jump (NTP, an operator); never use it to measure intervals.
  virtual std::int64_t UnixMillis() const = 0;
};

// The machine's clocks: std::chrono::steady_clock and system_clock.
class RealClock final : public Clock {
 public:
  std::int64_t NowMillis() const override {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  std::int64_t UnixMillis() const override {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
};

// The process's real clock (one stateless instance).
inline const Clock& SystemClock() {
  static const RealClock clock;
  return clock;
}

// A clock that moves only when told to; both readings move together.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::int64_t start_millis = 0, std::int64_t start_unix_millis = 0)
      : now_(start_millis), unix_offset_(start_unix_millis - start_millis) {}
  std::int64_t NowMillis() const override { return now_.load(); }
  std::int64_t UnixMillis() const override { return now_.load() + unix_offset_; }
  void Advance(std::int64_t millis) { now_.fetch_add(millis); }

 private:
  std::atomic<std::int64_t> now_;
  const std::int64_t unix_offset_;
};

}  // namespace shepherd
