#pragma once
// The numeric platform: what a simulation's bits depend on besides this program and its
// inputs. glibc chooses at load time between versions of its maths functions (sin, cos, tan,
// exp, log, atan2, and the float sinf/cosf that Box2D calls): on x86-64 CPUs with FMA and
// AVX2 it takes versions compiled with fused multiply-adds, which may round differently from
// the SSE2 ones. Two workers whose platform strings are equal give the same score bit for bit
// for the same genome, scenario and seed; two whose strings differ may not.
//
// The string names the C library's version, the maths variant the CPU selects, and a probe:
// a hash of the bits those functions return for a few thousand fixed arguments, so that a
// difference the name misses (another libm build, a tunable that turns a variant off) still
// shows. Opaque to its readers: compare it for equality only. Thread-safe; computed once
// (about 0.2 ms).
#include <string>

namespace shepherd::sim {

const std::string& NumericPlatform();

}  // namespace shepherd::sim
