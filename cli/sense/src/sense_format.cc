// The reports of `shepherd sense` (scene.h): text for people, JSON for programs.
#include <cmath>
#include <numbers>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/sense/scene.h"

namespace shepherd::sense {
namespace {

constexpr double kToDegrees = 180.0 / std::numbers::pi;
constexpr const char* kColourNames[sim::kNumColors] = {"cyan", "magenta", "yellow"};

const char* RoleName(sim::Role r) { return r == sim::Role::kShepherd ? "shepherd" : "sheep"; }

const char* LedName(sim::Led led) {
  switch (led) {
    case sim::Led::kCyan: return "cyan";
    case sim::Led::kMagenta: return "magenta";
    case sim::Led::kYellow: return "yellow";
    case sim::Led::kOff: break;
  }
  return "off";
}

const char* FloorName(sim::FloorColor c) {
  switch (c) {
    case sim::FloorColor::kBlack: return "black";
    case sim::FloorColor::kWhite: return "white";
    case sim::FloorColor::kGray: break;
  }
  return "gray";
}

std::string J(double v) {
  std::string out;
  AppendExactDouble(v, &out);
  return out;
}

}  // namespace

std::string SenseText(const std::vector<RobotSense>& robots) {
  std::string out;
  for (const RobotSense& r : robots) {
    const sim::Readings& in = r.readings;
    absl::StrAppendFormat(&out, "robot %d %s at (%.4f, %.4f) m heading %.2f deg led %s\n", r.id,
                          RoleName(r.role), r.position.x, r.position.y, r.heading * kToDegrees,
                          LedName(r.led));
    out += "  proximity";
    for (double p : in.proximity) absl::StrAppendFormat(&out, " %.3f", p);
    absl::StrAppendFormat(&out, "\n  P (%.3f, %.3f) length %.3f angle %.2f deg\n",
                          in.proximity_vector.x, in.proximity_vector.y,
                          in.proximity_vector.Length(), in.proximity_vector.Angle() * kToDegrees);
    out += "  ground";
    for (double g : in.ground_samples) absl::StrAppendFormat(&out, " %.3f", g);
    absl::StrAppendFormat(&out, " -> %s\n", FloorName(in.ground));
    for (int c = 0; c < sim::kNumColors; ++c) {
      const sim::ColorSignal& s = in.camera[c];
      absl::StrAppendFormat(&out, "  %-7s %s V (%.4f, %.4f) |V| %.4f\n", kColourNames[c],
                            s.seen ? "seen" : "-", s.vector.x, s.vector.y, s.vector.Length());
    }
    for (const sim::Blob& b : r.blobs) {
      absl::StrAppendFormat(&out, "  blob robot %d led %d %s %.3f cm %.2f deg\n", b.robot, b.led,
                            kColourNames[static_cast<int>(b.colour)], b.distance_cm,
                            b.angle * kToDegrees);
    }
  }
  return out;
}

std::string SenseJson(const std::vector<RobotSense>& robots) {
  std::string out = "{\"robots\":[";
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotSense& r = robots[i];
    const sim::Readings& in = r.readings;
    if (i > 0) out += ",";
    absl::StrAppend(&out, "{\"id\":", r.id, ",\"role\":\"", RoleName(r.role), "\",\"x\":",
                    J(r.position.x), ",\"y\":", J(r.position.y), ",\"heading_deg\":",
                    J(r.heading * kToDegrees), ",\"led\":\"", LedName(r.led),
                    "\",\"proximity\":[");
    for (int k = 0; k < sim::kNumProximity; ++k) {
      absl::StrAppend(&out, k > 0 ? "," : "", J(in.proximity[k]));
    }
    absl::StrAppend(&out, "],\"p\":[", J(in.proximity_vector.x), ",", J(in.proximity_vector.y),
                    "],\"ground_samples\":[");
    for (int g = 0; g < sim::kNumGround; ++g) {
      absl::StrAppend(&out, g > 0 ? "," : "", J(in.ground_samples[g]));
    }
    absl::StrAppend(&out, "],\"ground\":\"", FloorName(in.ground), "\",\"camera\":{");
    for (int c = 0; c < sim::kNumColors; ++c) {
      const sim::ColorSignal& s = in.camera[c];
      absl::StrAppend(&out, c > 0 ? "," : "", "\"", kColourNames[c], "\":{\"seen\":",
                      s.seen ? "true" : "false", ",\"v\":[", J(s.vector.x), ",", J(s.vector.y),
                      "]}");
    }
    out += "},\"blobs\":[";
    for (std::size_t b = 0; b < r.blobs.size(); ++b) {
      const sim::Blob& blob = r.blobs[b];
      absl::StrAppend(&out, b > 0 ? "," : "", "{\"robot\":", blob.robot, ",\"led\":", blob.led,
                      ",\"colour\":\"", kColourNames[static_cast<int>(blob.colour)],
                      "\",\"distance_cm\":", J(blob.distance_cm), ",\"angle_deg\":",
                      J(blob.angle * kToDegrees), "}");
    }
    out += "]}";
  }
  out += "]}\n";
  return out;
}

std::string PosesText(const std::vector<Pose>& poses) {
  std::string out = "tick robot x_cm y_cm yaw_deg\n";
  for (const Pose& p : poses) {
    absl::StrAppendFormat(&out, "%d %d %.5f %.5f %.4f\n", p.tick, p.robot, 100.0 * p.position.x,
                          100.0 * p.position.y, p.yaw * kToDegrees);
  }
  return out;
}

std::string PosesJson(const std::vector<Pose>& poses) {
  std::string out = "{\"poses\":[";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    absl::StrAppend(&out, i > 0 ? "," : "", "{\"tick\":", p.tick, ",\"robot\":", p.robot,
                    ",\"x_cm\":", J(100.0 * p.position.x), ",\"y_cm\":", J(100.0 * p.position.y),
                    ",\"yaw_deg\":", J(p.yaw * kToDegrees), "}");
  }
  out += "]}\n";
  return out;
}

}  // namespace shepherd::sense
