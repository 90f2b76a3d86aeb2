// Pistacchio's probabilistic finite-state machines (SPEC 4): the machine as data, and the
// controller that executes it on a robot.
//
// The text form (the AutoMoDe-compatible FSM string) is in fsm_string.h; the design space
// that Iterated F-race searches is in design_space.h.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/status.h"
#include "shepherd/common/rng.h"
#include "shepherd/control/behaviours.h"
#include "shepherd/control_interface/robot_io.h"

namespace shepherd::control {

// Behaviour ids of the FSM string.
enum class BehaviourId : int {
  kExploration = 0,
  kStop = 1,
  kCircling = 6,
  kColorFollowing = 8,
  kColorElusion = 9,
};

// Condition ids of the FSM string.
enum class ConditionId : int {
  kBlackFloor = 0,
  kGrayFloor = 1,
  kWhiteFloor = 2,
  kFixedProbability = 5,
  kColorDetection = 7,
};

// AutoMoDe's colour codes: `cle` (LEDs) may be any of them, `clr` and `l` (camera colours)
// only yellow, magenta or cyan.
inline constexpr int kCodeOff = 0;
inline constexpr int kCodeYellow = 4;
inline constexpr int kCodeMagenta = 5;
inline constexpr int kCodeCyan = 6;

bool IsBehaviourId(int id);
bool IsConditionId(int id);
bool IsCameraColorCode(int code);  // 4, 5 or 6
bool IsLedCode(int code);          // 0, 4, 5 or 6
sim::CameraColor CameraColorOfCode(int code);  // requires IsCameraColorCode
sim::Led LedOfCode(int code);                  // requires IsLedCode

// Fields a behaviour or condition does not use are 0, so that equal machines compare equal.
struct FsmTransition {
  int target = 0;  // index of the target state (absolute, never the transition's own state)
  ConditionId condition = ConditionId::kFixedProbability;
  double probability = 0.0;  // beta in [0, 1]
  int color = 0;             // delta (4, 5, 6) for color-detection, else 0
  friend bool operator==(const FsmTransition&, const FsmTransition&) = default;
};

struct FsmState {
  BehaviourId behaviour = BehaviourId::kStop;
  int rwm = 0;         // exploration: tau in 1..100, else 0
  double angle = 0.0;  // circling: theta in [-90, 90] degrees, else 0
  int color = 0;       // following / elusion: delta (4, 5, 6), else 0
  int led = kCodeOff;  // cle gamma: 0, 4, 5, 6
  std::vector<FsmTransition> transitions;  // 0..4; none when the machine has one state
  friend bool operator==(const FsmState&, const FsmState&) = default;
};

struct Fsm {
  std::vector<FsmState> states;  // 1..4; state 0 is the initial state
  friend bool operator==(const Fsm&, const Fsm&) = default;
};

inline constexpr int kMaxStates = 4;
inline constexpr int kMaxTransitions = 4;

// Checks every range and consistency rule of SPEC 4 (the ones the FSM string enforces).
// Error: InvalidArgument naming the state/transition and the field.
absl::Status ValidateFsm(const Fsm& fsm);

// Whether the stimulus of `t`'s condition is present in `in` (before its probability):
// the floor colour, a blob of the colour, or always for fixed-probability.
bool ConditionStimulus(const FsmTransition& t, const sim::Readings& in);

// Executes a machine (SPEC 4): starts in state 0. On the step a state is entered it runs the
// state's behaviour and tests no condition; on later steps it runs the behaviour, then tests
// the outgoing conditions in a random order (its own generator); the first that fires (its
// stimulus is present and a Bernoulli(beta) draw succeeds) moves the machine to its target,
// effective from the next step. Every step shows the state's LED colour.
class FsmController final : public sim::Controller {
 public:
  // `fsm` must be valid (ValidateFsm); it is shared, read-only, between robots.
  FsmController(std::shared_ptr<const Fsm> fsm, std::uint64_t seed);
  void Step(const sim::Readings& in, sim::Actuators& out) override;
  // What the current state's behaviour reads and, unless the state is being entered, its
  // conditions (FsmStateReads).
  sim::SensorReads Reads() const override {
    return entering_ ? reads_[current_].entering : reads_[current_].testing;
  }

  int current_state() const { return current_; }

 private:
  std::shared_ptr<const Fsm> fsm_;
  Rng rng_;
  std::vector<Exploration> explorations_;  // one per state (used by exploration states)
  std::vector<int> order_;                 // scratch: the transitions' testing order
  struct StateReads {
    sim::SensorReads entering, testing;
    sim::Vec2 circling;  // CirclingHeading of the state's angle, for circling states
  };
  std::vector<StateReads> reads_;  // per state
  int current_ = 0;
  bool entering_ = true;
};

// What a step in state `s` reads: its behaviour's (P, except to stop; the colour it follows or
// eludes), and with `conditions` also its transitions' (the colours they detect; floor
// conditions read the ground, which is always computed).
sim::SensorReads FsmStateReads(const FsmState& s, bool conditions);

// A factory making an FsmController per robot with the robot's seed. `fsm` must be valid.
sim::ControllerFactory FsmControllerFactory(Fsm fsm);

}  // namespace shepherd::control
