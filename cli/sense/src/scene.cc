// Scenes: parse and check (ParseScene), build the noise-free world, sense it (SenseScene) or
// drive it (DriveScene). The reports are sense_format.cc.
#include "shepherd/sense/scene.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/simulation_settings.h"
#include "shepherd/job/text_format.h"

namespace shepherd::sense {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// With no arena, the walls stand this far beyond everything a robot can reach.
constexpr double kNoArenaMargin = 1.0;  // m

absl::Status Bad(std::string_view field, std::string_view problem) {
  return absl::InvalidArgumentError(absl::StrCat(std::string(field), ": ", std::string(problem)));
}

bool AllFinite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

sim::FloorColor DiscColor(proto::SceneFloorDisc::Color c) {
  switch (c) {
    case proto::SceneFloorDisc::BLACK: return sim::FloorColor::kBlack;
    case proto::SceneFloorDisc::GRAY: return sim::FloorColor::kGray;
    default: return sim::FloorColor::kWhite;
  }
}

sim::FloorColor BaseColor(proto::Scene::BaseFloor c) {
  switch (c) {
    case proto::Scene::BLACK: return sim::FloorColor::kBlack;
    case proto::Scene::WHITE: return sim::FloorColor::kWhite;
    default: return sim::FloorColor::kGray;
  }
}

sim::Led RobotLed(proto::SceneRobot::Led led) {
  switch (led) {
    case proto::SceneRobot::CYAN: return sim::Led::kCyan;
    case proto::SceneRobot::MAGENTA: return sim::Led::kMagenta;
    case proto::SceneRobot::YELLOW: return sim::Led::kYellow;
    default: return sim::Led::kOff;
  }
}

// The scene's arena; with none, an octagon whose walls are `travel` + kNoArenaMargin beyond the
// farthest robot (so no ray, and no robot driving `travel`, reaches them).
sim::ArenaModel SceneArena(const proto::Scene& scene, double travel) {
  sim::ArenaModel arena;
  arena.base_floor = BaseColor(scene.floor());
  for (const proto::SceneFloorDisc& d : scene.discs()) {
    arena.discs.push_back({{d.x(), d.y()}, d.radius(), DiscColor(d.color())});
  }
  if (scene.arena() == proto::Scene::NONE) {
    double farthest = 0.0;
    for (const proto::SceneRobot& r : scene.robots()) {
      farthest = std::max(farthest, sim::Vec2{r.x(), r.y()}.Length());
    }
    arena.apothem = farthest + sim::kRobotRadius + travel + kNoArenaMargin;
  } else if (scene.apothem() > 0.0) {
    arena.apothem = scene.apothem();
  }
  return arena;
}

std::unique_ptr<sim::World> BuildWorld(const proto::Scene& scene, double travel) {
  SimulationSettings settings;
  settings.noise = false;
  auto world = std::make_unique<sim::World>(SceneArena(scene, travel), settings);
  for (const proto::SceneRobot& r : scene.robots()) {
    const sim::Role role =
        r.role() == proto::SceneRobot::SHEEP ? sim::Role::kSheep : sim::Role::kShepherd;
    world->AddRobot(role, {r.x(), r.y()}, r.heading_deg() * kDegree,
                    static_cast<std::uint64_t>(world->num_robots()), RobotLed(r.led()));
  }
  return world;
}

absl::Status CheckScene(const proto::Scene& scene) {
  if (scene.robots().empty()) return Bad("robots", "the scene has none");
  if (scene.robots_size() > kMaxRobots) {
    return Bad("robots", absl::StrCat("at most ", kMaxRobots, ", got ", scene.robots_size()));
  }
  if (!std::isfinite(scene.apothem()) || scene.apothem() < 0.0) {
    return Bad("apothem", "must be a finite number of metres >= 0 (0: the paper's 0.905)");
  }
  for (int i = 0; i < scene.discs_size(); ++i) {
    const proto::SceneFloorDisc& d = scene.discs(i);
    if (!AllFinite({d.x(), d.y(), d.radius()}) || d.radius() <= 0.0) {
      return Bad(absl::StrCat("discs[", i, "]"), "needs finite x, y and a radius > 0 m");
    }
  }
  const sim::ArenaModel arena = SceneArena(scene, 0.0);
  const std::vector<sim::Wall> walls = arena.Walls();
  for (int i = 0; i < scene.robots_size(); ++i) {
    const proto::SceneRobot& r = scene.robots(i);
    const std::string field = absl::StrCat("robots[", i, "]");
    if (!AllFinite({r.x(), r.y(), r.heading_deg()})) {
      return Bad(field, "x, y and heading_deg must be finite");
    }
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (sim::Dot(walls[w].normal, {r.x(), r.y()}) + sim::kRobotRadius > walls[w].offset + 1e-9) {
        return Bad(field, absl::StrCat("its body crosses wall ", w, " of the arena (apothem ",
                                       arena.apothem, " m)"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<proto::Scene> ParseScene(std::string_view text, std::string_view source_name) {
  proto::Scene scene;
  if (absl::Status parsed = ParseTextFormat(text, source_name, scene); !parsed.ok()) return parsed;
  if (absl::Status valid = CheckScene(scene); !valid.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(std::string(source_name), ": ", std::string(valid.message())));
  }
  return scene;
}

absl::StatusOr<proto::Scene> LoadSceneFile(const std::string& path) {
  auto text = ReadBoundedFile(path, "scene file");
  if (!text.ok()) return text.status();
  return ParseScene(*text, path);
}

absl::StatusOr<std::vector<RobotSense>> SenseScene(const proto::Scene& scene) {
  if (absl::Status valid = CheckScene(scene); !valid.ok()) return valid;
  std::unique_ptr<sim::World> world = BuildWorld(scene, 0.0);
  world->RecordBlobs(true);
  for (int i = 0; i < sim::kGroundHistorySteps; ++i) world->Sense();
  std::vector<RobotSense> out;
  for (int id = 0; id < world->num_robots(); ++id) {
    const std::span<const sim::Blob> blobs = world->blobs(id);
    out.push_back(RobotSense{id, world->role(id), world->position(id), world->heading(id),
                             world->led(id), world->readings(id),
                             std::vector<sim::Blob>(blobs.begin(), blobs.end())});
  }
  return out;
}

absl::StatusOr<std::vector<Pose>> DriveScene(const proto::Scene& scene, int steps, double left,
                                             double right) {
  if (absl::Status valid = CheckScene(scene); !valid.ok()) return valid;
  if (steps < 1 || steps > kMaxSenseSteps) {
    return Bad("steps", absl::StrCat("must be in [1, ", kMaxSenseSteps, "], got ", steps));
  }
  if (!AllFinite({left, right}) || std::abs(left) > sim::kMaxWheelSpeed ||
      std::abs(right) > sim::kMaxWheelSpeed) {
    return Bad("wheels", "each speed must be in [-12, 12] cm/s");
  }
  const double travel = steps * sim::kMaxWheelSpeed * 0.1;
  std::unique_ptr<sim::World> world = BuildWorld(scene, travel);
  const int n = world->num_robots();
  std::vector<double> yaw(n), last(n);
  for (int i = 0; i < n; ++i) {
    yaw[i] = scene.robots(i).heading_deg() * kDegree;
    last[i] = world->heading(i);
  }
  std::vector<Pose> poses;
  poses.reserve(static_cast<std::size_t>(steps) * n);
  for (int tick = 1; tick <= steps; ++tick) {
    for (int i = 0; i < n; ++i) world->SetActuators(i, sim::Actuators{left, right, world->led(i)});
    world->Advance();
    for (int i = 0; i < n; ++i) {
      const double now = world->heading(i);
      yaw[i] += std::remainder(now - last[i], 2.0 * std::numbers::pi);  // a tick turns < pi
      last[i] = now;
      poses.push_back(Pose{tick, i, world->position(i), yaw[i]});
    }
  }
  return poses;
}

}  // namespace shepherd::sense
