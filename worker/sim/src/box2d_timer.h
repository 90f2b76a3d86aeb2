// Box2D's profiling timer switched off (box2d_timer.cc). Private to shepherd_sim.
#pragma once

namespace shepherd::sim {

// Does nothing. Physics calls it so that the linker takes box2d_timer.o, and with it the
// b2Timer definitions, out of the static library into every program that simulates: nothing
// else refers to that object file, and an object file no one refers to is not linked.
void KeepBox2dTimerOverride();

}  // namespace shepherd::sim
