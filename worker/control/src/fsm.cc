#include "shepherd/control/fsm.h"

#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"

namespace shepherd::control {

bool IsBehaviourId(int id) { return id == 0 || id == 1 || id == 6 || id == 8 || id == 9; }
bool IsConditionId(int id) { return id == 0 || id == 1 || id == 2 || id == 5 || id == 7; }
bool IsCameraColorCode(int code) { return code >= 4 && code <= 6; }
bool IsLedCode(int code) { return code == 0 || IsCameraColorCode(code); }

sim::CameraColor CameraColorOfCode(int code) {
  switch (code) {
    case kCodeYellow: return sim::CameraColor::kYellow;
    case kCodeMagenta: return sim::CameraColor::kMagenta;
    default: return sim::CameraColor::kCyan;
  }
}

sim::Led LedOfCode(int code) {
  switch (code) {
    case kCodeYellow: return sim::Led::kYellow;
    case kCodeMagenta: return sim::Led::kMagenta;
    case kCodeCyan: return sim::Led::kCyan;
    default: return sim::Led::kOff;
  }
}

absl::Status ValidateFsm(const Fsm& fsm) {
  const int n = static_cast<int>(fsm.states.size());
  if (n < 1 || n > kMaxStates) {
    return absl::InvalidArgumentError(absl::StrCat("nstates: ", n, " is out of range 1..4"));
  }
  for (int i = 0; i < n; ++i) {
    const FsmState& s = fsm.states[i];
    const std::string where = absl::StrCat("state ", i, ": ");
    const int id = static_cast<int>(s.behaviour);
    if (!IsBehaviourId(id)) {
      return absl::InvalidArgumentError(absl::StrCat(where, "s: unknown behaviour ", id));
    }
    const bool explores = s.behaviour == BehaviourId::kExploration;
    const bool circles = s.behaviour == BehaviourId::kCircling;
    const bool colours = s.behaviour == BehaviourId::kColorFollowing ||
                         s.behaviour == BehaviourId::kColorElusion;
    if (explores ? (s.rwm < 1 || s.rwm > 100) : s.rwm != 0) {
      return absl::InvalidArgumentError(absl::StrCat(where, "rwm: ", s.rwm, " is invalid"));
    }
    if (circles ? !(s.angle >= -90.0 && s.angle <= 90.0) : s.angle != 0.0) {
      return absl::InvalidArgumentError(absl::StrCat(where, "ang: ", s.angle, " is invalid"));
    }
    if (colours ? !IsCameraColorCode(s.color) : s.color != 0) {
      return absl::InvalidArgumentError(absl::StrCat(where, "clr: ", s.color, " is invalid"));
    }
    if (!IsLedCode(s.led)) {
      return absl::InvalidArgumentError(absl::StrCat(where, "cle: ", s.led, " is invalid"));
    }
    const int m = static_cast<int>(s.transitions.size());
    if (n == 1 ? m != 0 : (m < 1 || m > kMaxTransitions)) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, "n: ", m, " transitions (need 1..4 when nstates > 1, else 0)"));
    }
    for (int j = 0; j < m; ++j) {
      const FsmTransition& t = s.transitions[j];
      const std::string at = absl::StrCat(where, "transition ", j, ": ");
      if (t.target < 0 || t.target >= n || t.target == i) {
        return absl::InvalidArgumentError(absl::StrCat(at, "target ", t.target, " is invalid"));
      }
      const int c = static_cast<int>(t.condition);
      if (!IsConditionId(c)) {
        return absl::InvalidArgumentError(absl::StrCat(at, "c: unknown condition ", c));
      }
      if (!(t.probability >= 0.0 && t.probability <= 1.0)) {
        return absl::InvalidArgumentError(absl::StrCat(at, "p: ", t.probability,
                                                       " is out of [0, 1]"));
      }
      const bool detects = t.condition == ConditionId::kColorDetection;
      if (detects ? !IsCameraColorCode(t.color) : t.color != 0) {
        return absl::InvalidArgumentError(absl::StrCat(at, "l: ", t.color, " is invalid"));
      }
    }
  }
  return absl::OkStatus();
}

bool ConditionStimulus(const FsmTransition& t, const sim::Readings& in) {
  switch (t.condition) {
    case ConditionId::kBlackFloor: return in.ground == sim::FloorColor::kBlack;
    case ConditionId::kGrayFloor: return in.ground == sim::FloorColor::kGray;
    case ConditionId::kWhiteFloor: return in.ground == sim::FloorColor::kWhite;
    case ConditionId::kFixedProbability: return true;
    case ConditionId::kColorDetection: return in.color(CameraColorOfCode(t.color)).seen;
  }
  return false;
}

sim::SensorReads FsmStateReads(const FsmState& s, bool conditions) {
  sim::SensorReads reads{0, s.behaviour != BehaviourId::kStop};
  if (s.behaviour == BehaviourId::kColorFollowing || s.behaviour == BehaviourId::kColorElusion) {
    reads.camera_colors |= sim::CameraColorBit(CameraColorOfCode(s.color));
  }
  if (!conditions) return reads;
  for (const FsmTransition& t : s.transitions) {
    if (t.condition == ConditionId::kColorDetection) {
      reads.camera_colors |= sim::CameraColorBit(CameraColorOfCode(t.color));
    }
  }
  return reads;
}

FsmController::FsmController(std::shared_ptr<const Fsm> fsm, std::uint64_t seed)
    : fsm_(std::move(fsm)), rng_(seed) {
  for (const FsmState& s : fsm_->states) {
    reads_.push_back({FsmStateReads(s, false), FsmStateReads(s, true), CirclingHeading(s.angle)});
  }
  for (const FsmState& s : fsm_->states) explorations_.emplace_back(s.rwm > 0 ? s.rwm : 1);
  order_.reserve(kMaxTransitions);
}

void FsmController::Step(const sim::Readings& in, sim::Actuators& out) {
  const FsmState& state = fsm_->states[current_];
  switch (state.behaviour) {
    case BehaviourId::kExploration:
      if (entering_) explorations_[current_].Reset();
      explorations_[current_].Step(in, rng_, out);
      break;
    case BehaviourId::kStop:
      out.left_speed = 0.0;
      out.right_speed = 0.0;
      break;
    case BehaviourId::kCircling:
      SteerTowards(CirclingDirection(in, reads_[current_].circling), out);
      break;
    case BehaviourId::kColorFollowing:
      SteerTowards(FollowingDirection(in, CameraColorOfCode(state.color)), out);
      break;
    case BehaviourId::kColorElusion:
      SteerTowards(ElusionDirection(in, CameraColorOfCode(state.color)), out);
      break;
  }
  out.led = LedOfCode(state.led);
  if (entering_) {
    entering_ = false;
    return;
  }
  const int m = static_cast<int>(state.transitions.size());
  if (m == 0) return;
  order_.clear();
  for (int j = 0; j < m; ++j) order_.push_back(j);
  for (int j = m - 1; j > 0; --j) {  // Fisher-Yates
    std::swap(order_[j], order_[static_cast<int>(rng_.UniformInt(0, j))]);
  }
  for (int j : order_) {
    const FsmTransition& t = state.transitions[j];
    if (ConditionStimulus(t, in) && rng_.Bernoulli(t.probability)) {
      current_ = t.target;
      entering_ = true;
      return;
    }
  }
}

sim::ControllerFactory FsmControllerFactory(Fsm fsm) {
  auto shared = std::make_shared<const Fsm>(std::move(fsm));
  return [shared](int /*index*/, std::uint64_t seed) -> std::unique_ptr<sim::Controller> {
    return std::make_unique<FsmController>(shared, seed);
  };
}

}  // namespace shepherd::control
