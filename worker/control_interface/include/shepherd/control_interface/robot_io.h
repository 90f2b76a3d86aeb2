// What a controller sees and what it sets: the RM 3.3 reference model of the e-puck
// (SPEC section 1). Controllers never see Box2D, positions or other robots' identities.
// The control interface (shepherd_control_interface, header-only): the simulator calls it and
// the controllers implement it, so the controllers link neither the simulator nor Box2D. Its
// types keep the namespace sim, in which both sides name them.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "shepherd/control_interface/geometry.h"

namespace shepherd::sim {

inline constexpr double kMaxWheelSpeed = 0.12;  // m/s, each wheel
inline constexpr int kNumProximity = 8;
inline constexpr int kNumGround = 3;
inline constexpr int kNumColors = 3;  // the colours the camera sees: cyan, magenta, yellow

enum class Led : std::uint8_t { kOff = 0, kCyan = 1, kMagenta = 2, kYellow = 3 };
enum class FloorColor : std::uint8_t { kBlack = 0, kGray = 1, kWhite = 2 };
// Index into Readings::camera.
enum class CameraColor : std::uint8_t { kCyan = 0, kMagenta = 1, kYellow = 2 };

// Sets of camera colours (SensorReads::camera_colors).
constexpr std::uint8_t CameraColorBit(CameraColor c) {
  return static_cast<std::uint8_t>(1u << static_cast<int>(c));
}
inline constexpr std::uint8_t kAllCameraColors = 0b111;

// What the camera reports for one colour.
struct ColorSignal {
  bool seen = false;  // cam_c: some LED of this colour is within camera range
  Vec2 vector{};      // V_c: sum over blobs at >= 6 cm of (1/(d_cm+1)) (cos t, sin t), robot frame
};

// One robot's sensor readings for one control step, in its own frame (x ahead, y left).
struct Readings {
  std::array<double, kNumProximity> proximity{};  // prox_i in [0, 1], SPEC's ray order
  Vec2 proximity_vector{};                          // P = sum prox_i (cos a_i, sin a_i), |P| <= 1
  std::array<double, kNumGround> ground_samples{};  // this step's noisy samples, [0, 1]
  FloorColor ground = FloorColor::kGray;            // the 5-step filtered ground reading
  std::array<ColorSignal, kNumColors> camera{};     // indexed by CameraColor

  const ColorSignal& color(CameraColor c) const { return camera[static_cast<int>(c)]; }
};

// What a controller's next Step reads (Controller::Reads). The simulator computes nothing else
// of that robot's readings for that step: a colour left out stays empty (not seen, V_c zero,
// no blobs), proximity left out reads 0 everywhere (P zero). Every noise draw is made all the
// same, so what one robot skips changes no other reading and no later step.
struct SensorReads {
  std::uint8_t camera_colors = kAllCameraColors;  // CameraColorBit set
  bool proximity = true;                          // proximity and proximity_vector
  // Everything (the default), nothing.
  static constexpr SensorReads All() { return {}; }
  static constexpr SensorReads None() { return {0, false}; }
};

// What a controller sets each step. Wheel targets are clamped by the simulator to
// [-kMaxWheelSpeed, kMaxWheelSpeed].
struct Actuators {
  double left_speed = 0.0;   // m/s
  double right_speed = 0.0;  // m/s
  Led led = Led::kOff;
};

// A robot's control software. Step is called once per control period (0.1 s) with that
// step's readings; it must fill `out` completely. A controller keeps its own state and its
// own random generator; it is used by one thread at a time.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual void Step(const Readings& in, Actuators& out) = 0;
  // What the next call of Step reads, asked before each step's readings are computed (so it
  // may change from step to step with the controller's state). A controller must not read what
  // it leaves out (SensorReads). Default: everything.
  virtual SensorReads Reads() const { return SensorReads::All(); }
};

// Makes the controller of the index-th robot of a group (0-based) with its own seed.
// Called once per robot per episode, before the first step.
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(int index, std::uint64_t seed)>;

}  // namespace shepherd::sim
