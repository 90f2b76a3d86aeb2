#include "shepherd/control/evocmy.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "absl/strings/str_cat.h"

namespace shepherd::control {
namespace {

constexpr double kSigmoidGain = 4.924273;  // (ref)

double GroundValue(sim::FloorColor c) {
  switch (c) {
    case sim::FloorColor::kBlack: return 0.0;
    case sim::FloorColor::kWhite: return 1.0;
    default: return 0.5;
  }
}

// The colour inputs' four directions, 45 + 90 q degrees. Computed once at start-up by the same
// library calls that computed them for every robot and step before (so the same bits); the
// barrier keeps the compiler from folding them at build time, where it may round differently
// from the library (test: EvoCmyTest.QuadrantDirectionsAreTheLibrarysCosAndSin).
const std::array<sim::Vec2, 4> kQuadrants = [] {
  std::array<sim::Vec2, 4> directions{};
  for (int q = 0; q < 4; ++q) {
    double angle = (45.0 + 90.0 * q) * std::numbers::pi / 180.0;
    asm volatile("" : "+m"(angle));
    directions[q] = sim::Vec2::FromAngle(angle);
  }
  return directions;
}();

}  // namespace

std::span<const sim::Vec2, 4> EvoCmyQuadrantDirections() { return kQuadrants; }

EvoCmyInputVector EvoCmyInputs(const sim::Readings& in) {
  EvoCmyInputVector x{};
  for (int i = 0; i < sim::kNumProximity; ++i) x[kEvoProximityInput + i] = in.proximity[i];
  const double ground = GroundValue(in.ground);
  for (int j = 0; j < sim::kNumGround; ++j) x[kEvoGroundInput + j] = ground;
  for (int c = 0; c < sim::kNumColors; ++c) {
    const sim::Vec2 v = in.camera[c].vector;
    const double length = v.Length();
    sim::Vec2 scaled{};
    if (length > 0.0) scaled = ((2.0 / (1.0 + std::exp(-length)) - 1.0) / length) * v;
    for (int q = 0; q < 4; ++q) {
      const double projection = sim::Dot(scaled, kQuadrants[q]);
      x[kEvoColorInput + 4 * c + q] = projection > 0.0 ? projection : 0.0;
    }
  }
  x[kEvoBiasInput] = 1.0;
  return x;
}

// Two outputs at a time in SSE2 lanes: each lane sums its weights times the inputs in input
// order, as the scalar loop does, and packed operations round as scalar ones, so the sums are
// the scalar loop's bit for bit (kept under #else).
EvoCmyOutputVector EvoCmyOutputs(const EvoCmyGenome& genome, const EvoCmyInputVector& x) {
  EvoCmyOutputVector o{};
#ifdef __SSE2__
  static_assert(kEvoOutputs % 2 == 0);
  for (int k = 0; k < kEvoOutputs; k += 2) {
    const double* g0 = genome.data() + k * kEvoInputs;
    const double* g1 = g0 + kEvoInputs;
    __m128d sum = _mm_setzero_pd();
    for (int i = 0; i < kEvoInputs; ++i) {
      sum = _mm_add_pd(sum, _mm_mul_pd(_mm_set_pd(g1[i], g0[i]), _mm_set1_pd(x[i])));
    }
    alignas(16) double sums[2];
    _mm_store_pd(sums, sum);
    o[k] = 1.0 / (1.0 + std::exp(-kSigmoidGain * sums[0]));
    o[k + 1] = 1.0 / (1.0 + std::exp(-kSigmoidGain * sums[1]));
  }
#else
  for (int k = 0; k < kEvoOutputs; ++k) {
    double sum = 0.0;
    for (int i = 0; i < kEvoInputs; ++i) sum += genome[k * kEvoInputs + i] * x[i];
    o[k] = 1.0 / (1.0 + std::exp(-kSigmoidGain * sum));
  }
#endif
  return o;
}

void EvoCmyActuators(const EvoCmyOutputVector& o, sim::Actuators& out) {
  out.left_speed = sim::kMaxWheelSpeed * (o[0] - o[1]);
  out.right_speed = sim::kMaxWheelSpeed * (o[2] - o[3]);
  // o5..o8 stand for off, cyan, magenta, yellow; strict '>' keeps the first on a tie.
  int best = 4;
  for (int k = 5; k < 8; ++k) {
    if (o[k] > o[best]) best = k;
  }
  static constexpr sim::Led kLeds[] = {sim::Led::kOff, sim::Led::kCyan, sim::Led::kMagenta,
                                       sim::Led::kYellow};
  out.led = kLeds[best - 4];
}

void EvoCmyController::Step(const sim::Readings& in, sim::Actuators& out) {
  EvoCmyActuators(EvoCmyOutputs(*genome_, EvoCmyInputs(in)), out);
}

sim::ControllerFactory EvoCmyControllerFactory(EvoCmyGenome genome) {
  auto shared = std::make_shared<const EvoCmyGenome>(std::move(genome));
  return [shared](int, std::uint64_t) -> std::unique_ptr<sim::Controller> {
    // The controller holds a raw pointer; keep the genome alive with an owning wrapper.
    struct Owning final : sim::Controller {
      explicit Owning(std::shared_ptr<const EvoCmyGenome> g) : genome(std::move(g)), net(genome.get()) {}
      void Step(const sim::Readings& in, sim::Actuators& out) override { net.Step(in, out); }
      std::shared_ptr<const EvoCmyGenome> genome;
      EvoCmyController net;
    };
    return std::make_unique<Owning>(shared);
  };
}

}  // namespace shepherd::control
