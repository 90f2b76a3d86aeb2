// Random valid state machines for property tests.
#pragma once

#include <cmath>

#include "shepherd/common/rng.h"
#include "shepherd/control/fsm.h"

namespace shepherd::control {

// A uniformly random valid machine. decimals < 0: reals with full precision; otherwise
// rounded to that many decimal places (as irace produces them).
inline Fsm RandomFsm(Rng& rng, int decimals = -1) {
  auto real = [&](double lo, double hi) {
    double v = rng.Uniform(lo, hi);
    if (rng.Bernoulli(0.05)) v = rng.Bernoulli(0.5) ? lo : hi;  // the bounds are valid too
    if (decimals >= 0) {
      const double scale = std::pow(10.0, decimals);
      v = std::nearbyint(v * scale) / scale;
    }
    return v == 0.0 ? 0.0 : v;
  };
  static constexpr BehaviourId kBehaviours[] = {
      BehaviourId::kExploration, BehaviourId::kStop, BehaviourId::kCircling,
      BehaviourId::kColorFollowing, BehaviourId::kColorElusion};
  static constexpr ConditionId kConditions[] = {
      ConditionId::kBlackFloor, ConditionId::kGrayFloor, ConditionId::kWhiteFloor,
      ConditionId::kFixedProbability, ConditionId::kColorDetection};
  static constexpr int kLeds[] = {0, 4, 5, 6};
  Fsm fsm;
  const int n = static_cast<int>(rng.UniformInt(1, kMaxStates));
  fsm.states.resize(n);
  for (int i = 0; i < n; ++i) {
    FsmState& s = fsm.states[i];
    s.behaviour = kBehaviours[rng.UniformInt(0, 4)];
    if (s.behaviour == BehaviourId::kExploration) s.rwm = static_cast<int>(rng.UniformInt(1, 100));
    if (s.behaviour == BehaviourId::kCircling) s.angle = real(-90, 90);
    if (s.behaviour == BehaviourId::kColorFollowing || s.behaviour == BehaviourId::kColorElusion) {
      s.color = static_cast<int>(rng.UniformInt(4, 6));
    }
    s.led = kLeds[rng.UniformInt(0, 3)];
    if (n == 1) continue;
    const int m = static_cast<int>(rng.UniformInt(1, kMaxTransitions));
    for (int j = 0; j < m; ++j) {
      FsmTransition t;
      const int k = static_cast<int>(rng.UniformInt(0, n - 2));
      t.target = k < i ? k : k + 1;
      t.condition = kConditions[rng.UniformInt(0, 4)];
      t.probability = real(0, 1);
      if (t.condition == ConditionId::kColorDetection) {
        t.color = static_cast<int>(rng.UniformInt(4, 6));
      }
      s.transitions.push_back(t);
    }
  }
  return fsm;
}

}  // namespace shepherd::control
