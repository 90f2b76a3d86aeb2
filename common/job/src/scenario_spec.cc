#include "shepherd/job/scenario_spec.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/genome_text.h"
#include "shepherd/common/start_disc.h"
#include "shepherd/job/settings_proto.h"
#include "shepherd/job/text_format.h"
#include "shepherd/job/utf8_fields.h"

namespace shepherd {

// The nine files' texts, generated from configs/scenarios/ (common/job/CMakeLists.txt).
std::string_view PaperScenarioTextByName(std::string_view name);

namespace {

absl::Status Bad(const std::string& field, const std::string& message) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", message));
}

std::string Num(double v) { return absl::StrFormat("%g", v); }

bool Finite(double v) { return std::isfinite(v); }

// A wall of a convex arena: every point p inside has Dot(normal, p) <= offset.
struct Line {
  double nx = 0.0, ny = 0.0, offset = 0.0;
};

// The arena's walls (checked: the shape is valid) in the simulator's order.
std::vector<Line> ArenaLines(const proto::ArenaSpec& arena) {
  std::vector<Line> lines;
  if (arena.has_regular()) {
    const int sides = arena.regular().sides();
    const double step = 2.0 * std::numbers::pi / sides;
    const double first = arena.regular().rotation_deg() * std::numbers::pi / 180.0;
    for (int k = 0; k < sides; ++k) {
      lines.push_back({std::cos(first + k * step), std::sin(first + k * step), arena.regular().apothem()});
    }
    return lines;
  }
  const auto& v = arena.convex().vertices();
  for (int k = 0; k < v.size(); ++k) {
    const auto& a = v[k];
    const auto& b = v[(k + 1) % v.size()];
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double length = std::sqrt(dx * dx + dy * dy);
    const double nx = dy / length, ny = -dx / length;
    lines.push_back({nx, ny, nx * a.x() + ny * a.y()});
  }
  return lines;
}

absl::Status CheckArena(const proto::ArenaSpec& arena) {
  if (arena.has_regular()) {
    const auto& r = arena.regular();
    if (r.sides() < 3 || r.sides() > kMaxArenaSides) {
      return Bad("arena.regular.sides", absl::StrCat("must be in [3, ", kMaxArenaSides, "], got ", r.sides()));
    }
    const double circum = r.apothem() / std::cos(std::numbers::pi / r.sides());
    if (!(r.apothem() > 0.0) || !Finite(r.apothem()) || circum > kMaxArenaRadius) {
      return Bad("arena.regular.apothem",
                 absl::StrCat("must be > 0 m with corners at most ", Num(kMaxArenaRadius), " m out, got ",
                              Num(r.apothem())));
    }
    if (!Finite(r.rotation_deg())) return Bad("arena.regular.rotation_deg", "must be a finite number");
    return absl::OkStatus();
  }
  if (!arena.has_convex()) return Bad("arena", "missing (regular { ... } or convex { ... })");
  const auto& v = arena.convex().vertices();
  if (v.size() < 3 || v.size() > kMaxArenaSides) {
    return Bad("arena.convex.vertices",
               absl::StrCat("must be 3 to ", kMaxArenaSides, " corners, got ", v.size()));
  }
  for (int k = 0; k < v.size(); ++k) {
    const std::string field = absl::StrCat("arena.convex.vertices[", k, "]");
    if (!Finite(v[k].x()) || !Finite(v[k].y())) return Bad(field, "must be finite");
    if (std::sqrt(v[k].x() * v[k].x() + v[k].y() * v[k].y()) > kMaxArenaRadius) {
      return Bad(field, absl::StrCat("must be at most ", Num(kMaxArenaRadius), " m from (0, 0)"));
    }
    const auto& a = v[k];
    const auto& b = v[(k + 1) % v.size()];
    const auto& c = v[(k + 2) % v.size()];
    const double cross = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
    if (!(cross > 0.0)) {
      return Bad(absl::StrCat("arena.convex.vertices[", (k + 1) % v.size(), "]"),
                 "the corners must turn left at every corner (counter-clockwise, strictly convex)");
    }
  }
  // Convex and turning left everywhere, the corners go round once only if their angles about
  // any inside point add up to 2 pi; the simulator also needs (0, 0) inside.
  double turn = 0.0;
  for (int k = 0; k < v.size(); ++k) {
    const auto& a = v[k];
    const auto& b = v[(k + 1) % v.size()];
    turn += std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
  }
  for (const Line& line : ArenaLines(arena)) {
    if (!(line.offset > 0.0)) return Bad("arena.convex", "must contain (0, 0) strictly inside");
  }
  if (std::abs(turn - 2.0 * std::numbers::pi) > 1e-6) {
    return Bad("arena.convex", "the corners must go round (0, 0) once");
  }
  return absl::OkStatus();
}

bool KnownColor(proto::FloorSpec::Color c) { return proto::FloorSpec::Color_IsValid(c); }

absl::Status CheckFloor(const proto::FloorSpec& floor) {
  if (floor.discs_size() + floor.rectangles_size() > kMaxFloorPatches) {
    return Bad("floor", absl::StrCat("at most ", kMaxFloorPatches, " discs and rectangles, got ",
                                     floor.discs_size() + floor.rectangles_size()));
  }
  for (int i = 0; i < floor.discs_size(); ++i) {
    const auto& d = floor.discs(i);
    const std::string field = absl::StrCat("floor.discs[", i, "]");
    if (!Finite(d.x()) || !Finite(d.y())) return Bad(field, "the centre must be finite");
    if (!(d.radius() > 0.0) || d.radius() > 2 * kMaxArenaRadius) {
      return Bad(field + ".radius", absl::StrCat("must be in (0, ", Num(2 * kMaxArenaRadius), "] m, got ", Num(d.radius())));
    }
  }
  for (int i = 0; i < floor.rectangles_size(); ++i) {
    const auto& r = floor.rectangles(i);
    const std::string field = absl::StrCat("floor.rectangles[", i, "]");
    for (double v : {r.x_min(), r.y_min(), r.x_max(), r.y_max()}) {
      if (!Finite(v)) return Bad(field, "its corners must be finite");
    }
    if (!(r.x_min() < r.x_max()) || !(r.y_min() < r.y_max())) {
      return Bad(field, "needs x_min < x_max and y_min < y_max");
    }
  }
  return absl::OkStatus();
}

std::string GroupField(int group) {
  return group == 0 ? "designed" : absl::StrCat("others[", group - 1, "]");
}

const proto::GroupSpec& Group(const proto::ScenarioSpec& spec, int group) {
  return group == 0 ? spec.designed() : spec.others(group - 1);
}

bool SameDisc(const proto::StartRegion& a, const proto::StartRegion& b) {
  return a.x() == b.x() && a.y() == b.y() && a.radius() == b.radius();
}

absl::Status CheckGroups(const proto::ScenarioSpec& spec) {
  if (!spec.has_designed()) return Bad("designed", "missing (the group whose software is designed)");
  if (spec.others_size() > kMaxOtherGroups) {
    return Bad("others", absl::StrCat("at most ", kMaxOtherGroups, " groups, got ", spec.others_size()));
  }
  const std::vector<Line> walls = ArenaLines(spec.arena());
  const int groups = 1 + spec.others_size();
  std::set<std::string> names;
  for (int g = 0; g < groups; ++g) {
    const proto::GroupSpec& group = Group(spec, g);
    const std::string field = GroupField(g);
    if (!group.has_count()) return Bad(field + ".count", "missing");
    if (group.count() < 0 || group.count() > kMaxRobots) {
      return Bad(field + ".count", absl::StrCat("must be in [0, ", kMaxRobots, "], got ", group.count()));
    }
    if (!names.insert(GroupName(spec, g)).second) {
      return Bad(field + ".name", absl::StrCat("'", GroupName(spec, g), "' names two groups"));
    }
    if (!proto::GroupSpec::Led_IsValid(group.led())) return Bad(field + ".led", "unknown colour");
    if (g == 0 && group.software_case() != proto::GroupSpec::SOFTWARE_NOT_SET) {
      return Bad("designed", "has no software of its own (it is what is designed)");
    }
    if (g > 0) {
      switch (group.software_case()) {
        case proto::GroupSpec::SOFTWARE_NOT_SET:
          return Bad(field, "missing its software (sheep { ... }, fsm: \"...\" or evocmy: \"...\")");
        case proto::GroupSpec::kSheep: {
          const proto::SheepRules& s = group.sheep();
          if (s.kind() == proto::SheepRules::KIND_UNSPECIFIED || !proto::SheepRules::Kind_IsValid(s.kind())) {
            return Bad(field + ".sheep.kind", "missing (C1, C2 or C3)");
          }
          for (auto [name, led] : {std::pair{"repelled_by", s.repelled_by()},
                                   std::pair{"attracted_by", s.attracted_by()},
                                   std::pair{"shows", s.shows()}}) {
            if (!proto::GroupSpec::Led_IsValid(led) || (led == proto::GroupSpec::OFF && std::string(name) != "shows")) {
              return Bad(absl::StrCat(field, ".sheep.", name), "must be CYAN, MAGENTA or YELLOW");
            }
          }
          if (!KnownColor(s.halt_on())) return Bad(field + ".sheep.halt_on", "unknown colour");
          if (s.has_obstacle_threshold() &&
              !(s.obstacle_threshold() >= 0.0 && s.obstacle_threshold() <= 1.0)) {
            return Bad(field + ".sheep.obstacle_threshold",
                       absl::StrCat("must be in [0, 1], got ", Num(s.obstacle_threshold())));
          }
          break;
        }
        case proto::GroupSpec::kFsm:
          if (group.fsm().rfind("--", 0) != 0) return Bad(field + ".fsm", "must be an FSM string (--nstates ...)");
          break;
        case proto::GroupSpec::kEvocmy:
          if (auto genome = ParseGenome(group.evocmy()); !genome.ok()) {
            return Bad(field + ".evocmy", std::string(genome.status().message()));
          }
          break;
      }
    }
    if (!group.has_start()) return Bad(field + ".start", "missing (x, y, radius)");
    const proto::StartRegion& start = group.start();
    if (!Finite(start.x()) || !Finite(start.y())) return Bad(field + ".start", "the centre must be finite");
    if (!(start.radius() > 0.0) || !Finite(start.radius())) {
      return Bad(field + ".start.radius", absl::StrCat("must be > 0 m, got ", Num(start.radius())));
    }
    for (const Line& w : walls) {
      if (w.nx * start.x() + w.ny * start.y() + start.radius() + kRobotBodyRadius > w.offset) {
        return Bad(field + ".start", absl::StrCat("the start disc of radius ", Num(start.radius()),
                                                  " m about (", Num(start.x()), ", ", Num(start.y()),
                                                  ") does not fit inside the arena's walls"));
      }
    }
  }
  // Groups sharing a start disc fit it together (named at the last of them); different discs
  // keep apart.
  for (int g = 0; g < groups; ++g) {
    const proto::StartRegion& start = Group(spec, g).start();
    int together = 0;
    bool last = true;
    for (int h = 0; h < groups; ++h) {
      const proto::StartRegion& other = Group(spec, h).start();
      if (SameDisc(start, other)) {
        together += Group(spec, h).count();
        if (h > g) last = false;
        continue;
      }
      const double dx = other.x() - start.x(), dy = other.y() - start.y();
      if (std::sqrt(dx * dx + dy * dy) < start.radius() + other.radius() + 2 * kRobotBodyRadius) {
        return Bad(GroupField(std::max(g, h)) + ".start",
                   absl::StrCat("overlaps the start disc of ", GroupField(std::min(g, h)),
                                " (give both the same disc, or discs apart)"));
      }
    }
    if (!last) continue;
    if (absl::Status fits = CheckRobotsFitStartDisc(together, start.radius()); !fits.ok()) {
      return Bad(GroupField(g) + ".count",
                 absl::StrCat(fits.message(), together > Group(spec, g).count() ? " with the groups that share it" : ""));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckObjective(const proto::ScenarioSpec& spec) {
  const proto::ObjectiveSpec& o = spec.objective();
  if (o.term() == proto::ObjectiveSpec::TERM_UNSPECIFIED || !proto::ObjectiveSpec::Term_IsValid(o.term())) {
    return Bad("objective.term", "missing (MEAN_DISTANCE_TO_CENTROID or OUTSIDE_PATCHES)");
  }
  if (!proto::ObjectiveSpec::When_IsValid(o.when())) return Bad("objective.when", "unknown");
  bool named = false;
  for (int g = 0; g <= spec.others_size(); ++g) named = named || GroupName(spec, g) == o.group();
  if (!named) return Bad("objective.group", absl::StrCat("'", o.group(), "' names no group"));
  if (!KnownColor(o.patch_color())) return Bad("objective.patch_color", "unknown colour");
  if (o.term() == proto::ObjectiveSpec::OUTSIDE_PATCHES) {
    auto colour = [](proto::FloorSpec::Color c) {
      return c == proto::FloorSpec::COLOR_DEFAULT ? proto::FloorSpec::WHITE : c;
    };
    const auto wanted = colour(o.patch_color());
    bool any = false;
    for (const auto& d : spec.floor().discs()) any = any || colour(d.color()) == wanted;
    for (const auto& r : spec.floor().rectangles()) any = any || colour(r.color()) == wanted;
    if (!any) {
      return Bad("objective.patch_color", absl::StrCat("the floor has no ", proto::FloorSpec::Color_Name(wanted),
                                                       " patch to count robots on"));
    }
  }
  return absl::OkStatus();
}

// A rule's error "FIELD: message" -> "SOURCE:LINE:COLUMN: FIELD: message".
absl::Status Locate(const absl::Status& error, std::string_view source,
                    const google::protobuf::TextFormat::ParseInfoTree& locations) {
  const std::string message(error.message());
  const std::string path = message.substr(0, message.find(": "));
  const std::string at = FieldPosition(locations, *proto::ScenarioSpec::descriptor(),
                                       path.rfind("simulation.", 0) == 0 ? path.substr(11) : path);
  return absl::InvalidArgumentError(
      absl::StrCat(std::string(source), ":", at.empty() ? std::string(" ") : at + ": ", message));
}

}  // namespace

std::string_view PaperScenarioText(const Scenario& scenario) {
  return PaperScenarioTextByName(ScenarioName(scenario));
}

bool IsScenarioPath(std::string_view arg) {
  return arg.find('/') != std::string_view::npos ||
         (arg.size() >= 6 && arg.substr(arg.size() - 6) == ".txtpb");
}

std::string GroupName(const proto::ScenarioSpec& spec, int group) {
  const std::string& name = Group(spec, group).name();
  if (!name.empty()) return name;
  if (group == 0) return "shepherds";
  if (group == 1) return "sheep";
  return absl::StrCat("group", group);
}

absl::Status ValidateScenario(const proto::ScenarioSpec& spec) {
  if (absl::Status utf8 = ValidateUtf8Fields(spec); !utf8.ok()) return utf8;
  if (spec.name().empty()) return Bad("name", "missing (a label, e.g. \"herding-20\")");
  if (spec.name().size() > 200) return Bad("name", "at most 200 bytes");
  if (absl::Status s = CheckArena(spec.arena()); !s.ok()) return s;
  if (!KnownColor(spec.floor().base())) return Bad("floor.base", "unknown colour");
  if (absl::Status s = CheckFloor(spec.floor()); !s.ok()) return s;
  if (absl::Status s = CheckGroups(spec); !s.ok()) return s;
  return CheckObjective(spec);
}

void ApplySimulationOverrides(const proto::SimulationSettings& s, proto::ScenarioSpec& spec) {
  if (s.has_shepherds()) spec.mutable_designed()->set_count(s.shepherds());
  if (s.has_sheep() && spec.others_size() > 0) spec.mutable_others(0)->set_count(s.sheep());
  if (s.has_control_steps()) spec.set_control_steps(s.control_steps());
  if (s.has_control_period()) spec.set_control_period(s.control_period());
  if (s.has_noise()) spec.mutable_robot()->set_noise(s.noise());
  if (s.has_camera_range()) spec.mutable_robot()->set_camera_range(s.camera_range());
}

SimulationSettings ScenarioSettings(const proto::ScenarioSpec& spec,
                                    const proto::SimulationSettings& simulation) {
  SimulationSettings s = SimulationSettingsFromProto(simulation);
  s.shepherds = spec.designed().count();
  std::int64_t others = 0;
  for (const proto::GroupSpec& g : spec.others()) others += g.count();
  s.sheep = static_cast<int>(std::min<std::int64_t>(others, 1'000'000'000));
  if (spec.has_control_steps()) s.control_steps = spec.control_steps();
  if (spec.has_control_period()) s.control_period = spec.control_period();
  const proto::RobotModel& r = spec.robot();
  if (r.has_noise()) s.noise = r.noise();
  if (r.has_proximity_noise()) s.proximity_noise = r.proximity_noise();
  if (r.has_ground_noise()) s.ground_noise = r.ground_noise();
  if (r.has_wheel_noise()) s.wheel_noise = r.wheel_noise();
  if (r.has_proximity_range()) s.proximity_range = r.proximity_range();
  if (r.has_camera_range()) s.camera_range = r.camera_range();
  if (r.has_max_wheel_speed()) s.max_wheel_speed = r.max_wheel_speed();
  return s;
}

absl::StatusOr<ResolvedScenario> ResolveScenario(std::string_view text, std::string_view source_name,
                                                 const proto::SimulationSettings& simulation) {
  if (text.size() > kMaxScenarioTextBytes) {
    return absl::InvalidArgumentError(absl::StrCat(std::string(source_name), ": a scenario is at most ",
                                                   kMaxScenarioTextBytes, " bytes, got ", text.size()));
  }
  ResolvedScenario out;
  google::protobuf::TextFormat::ParseInfoTree locations;
  if (absl::Status parsed = ParseTextFormat(text, source_name, out.spec, &locations); !parsed.ok()) {
    return parsed;
  }
  ApplySimulationOverrides(simulation, out.spec);
  if (absl::Status valid = ValidateScenario(out.spec); !valid.ok()) {
    return Locate(valid, source_name, locations);
  }
  out.settings = ScenarioSettings(out.spec, simulation);
  if (absl::Status valid = ValidateSimulationSettings(out.settings); !valid.ok()) {
    return Locate(valid, source_name, locations);
  }
  return out;
}

absl::StatusOr<ScenarioSource> ReadScenarioArg(std::string_view arg) {
  ScenarioSource source;
  source.origin = std::string(arg);
  if (IsScenarioPath(arg)) {
    auto text = ReadBoundedFile(std::string(arg), "scenario file", kMaxScenarioTextBytes);
    if (!text.ok()) return text.status();
    source.text = *std::move(text);
  } else {
    auto scenario = ParseScenario(arg);
    if (!scenario.ok()) return scenario.status();
    source.text = std::string(PaperScenarioText(*scenario));
  }
  auto resolved = ResolveScenario(source.text, source.origin);
  if (!resolved.ok()) return resolved.status();
  source.name = resolved->spec.name();
  return source;
}

}  // namespace shepherd
