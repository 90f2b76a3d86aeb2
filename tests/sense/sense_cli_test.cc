// `shepherd sense` as a user runs it: SPEC 1's wheel figure and a proximity figure from the
// binary's JSON, and a bad scene as one line on stderr with exit code 1.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "gtest/gtest.h"
#include "shepherd/common/subprocess.h"

namespace {

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : ".";
}

struct Outcome {
  int code = -1;
  std::string out;
};

Outcome Shell(const std::string& command) {
  shepherd::SpawnOptions options;
  options.argv = {"/bin/sh", "-c", command};
  auto run = shepherd::RunCapturingStdout(options);
  Outcome r;
  if (run.ok() && run->exit.signal == 0) r.code = run->exit.code;
  if (run.ok()) r.out = run->out;
  return r;
}

// The number after "key": in the last object of `json` that has it.
double LastNumber(const std::string& json, const std::string& key) {
  const auto at = json.rfind("\"" + key + "\":");
  if (at == std::string::npos) return NAN;
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

std::string Scene(const std::string& name, const std::string& text) {
  const std::string path = Env("TMPDIR") == "." ? "/tmp" : Env("TMPDIR");
  const std::string file = path + "/shepherd_sense_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(file) << text;
  return file;
}

const std::string kShepherd = Env("SHEPHERD_BINARY_DIR") + "/cli/shepherd";

TEST(SenseCliTest, PrintsTheMeasuredPoseAndReadings) {
  const std::string scene = Scene("one.txtpb", "arena: NONE robots { x: 0 y: 0 }");
  const Outcome drive = Shell(kShepherd + " sense --scene " + scene + " --steps 10 --wheels 0,12 --json");
  ASSERT_EQ(drive.code, 0) << drive.out;
  EXPECT_NEAR(LastNumber(drive.out, "x_cm"), 2.617, 0.01);
  EXPECT_NEAR(LastNumber(drive.out, "y_cm"), 3.996, 0.01);
  EXPECT_NEAR(LastNumber(drive.out, "yaw_deg"), 128.43, 0.05);

  // The first tick from rest of unequal wheels: 0.7425 cm along the start heading.
  const Outcome first =
      Shell(kShepherd + " sense --scene " + scene + " --steps 1 --wheels 6,12 --json");
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_NEAR(LastNumber(first.out, "x_cm"), 0.7425, 1e-5);
  EXPECT_NEAR(LastNumber(first.out, "y_cm"), 0.0, 1e-5);

  const std::string two =
      Scene("two.txtpb", "arena: NONE robots { x: 0 } robots { x: 0.09 heading_deg: 180 }");
  const Outcome sense = Shell(kShepherd + " sense --scene " + two + " --json");
  ASSERT_EQ(sense.code, 0) << sense.out;
  const auto at = sense.out.find("\"proximity\":[");
  ASSERT_NE(at, std::string::npos) << sense.out;
  EXPECT_NEAR(std::strtod(sense.out.c_str() + at + 13, nullptr), 0.415, 1e-3);
  std::remove(scene.c_str());
  std::remove(two.c_str());
}

TEST(SenseCliTest, ABadSceneIsOneLineAndExitOne) {
  const std::string scene = Scene("bad.txtpb", "robots { x: 2 }");
  const Outcome bad = Shell(kShepherd + " sense --scene " + scene + " 2>&1");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("robots[0]: its body crosses wall"), std::string::npos) << bad.out;
  EXPECT_EQ(bad.out.find('\n'), bad.out.size() - 1) << bad.out;
  const Outcome wheels = Shell(kShepherd + " sense --scene " + scene + " --steps 3 2>&1");
  EXPECT_EQ(wheels.code, 1);
  std::remove(scene.c_str());
}

}  // namespace
