// Box2D 2.4.1 times every part of every b2World::Step for b2World::GetProfile(), which the
// simulator never reads: about 70 gettimeofday calls a Step at 15 robots, measured at 19% of
// an episode (+5% in b2Timer itself; docs/simulator.md). Debian ships Box2D as a shared
// library whose calls to b2Timer go through the PLT, so the definitions below, linked into
// the executable, take their place (ELF symbol interposition, as malloc replacements work)
// and make the profiling timer free. Physics' call to KeepBox2dTimerOverride() makes sure
// this file is linked wherever the simulator is. Box2dTimerDisabled() (world.h) lets a test
// check that the override is active; with a static Box2D the duplicate definitions would
// fail the link instead of silently doing nothing.
#include "box2d_timer.h"

#include <chrono>

#include "box2d/box2d.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

void KeepBox2dTimerOverride() {}

bool Box2dTimerDisabled() {
  b2Timer timer;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(2)) {
  }
  return timer.GetMilliseconds() == 0.0f;
}

}  // namespace shepherd::sim

b2Timer::b2Timer() {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
