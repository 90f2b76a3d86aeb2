// Scenes for `shepherd sense`: what is refused (one line naming the field), the example scene,
// and the reports' shape.
#include <fstream>
#include <string>

#include "gtest/gtest.h"
#include "shepherd/sense/scene.h"

namespace shepherd::sense {
namespace {

std::string ErrorOf(const std::string& text) {
  auto scene = ParseScene(text, "s.txtpb");
  return scene.ok() ? std::string("ok") : std::string(scene.status().message());
}

TEST(SceneTest, BadScenesAreRefusedInOneLineNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "s.txtpb: robots: the scene has none"},
      {"robots { x: 0.9 }", "s.txtpb: robots[0]: its body crosses wall 0"},
      {"robots { x: 0 } robots { x: nan }", "s.txtpb: robots[1]: x, y and heading_deg"},
      {"robots { x: 0 } discs { radius: 0 }", "s.txtpb: discs[0]: needs finite x, y and a radius"},
      {"robots { x: 0 } apothem: -1", "s.txtpb: apothem: must be"},
      {"robots { x: 0 led: PURPLE }", "s.txtpb:1:"},
  };
  for (const auto& [text, start] : cases) {
    const std::string error = ErrorOf(text);
    EXPECT_EQ(error.rfind(start, 0), 0u) << text << " -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  // With no arena there are no walls to cross.
  EXPECT_EQ(ErrorOf("arena: NONE robots { x: 5 }"), "ok");
}

TEST(SceneTest, DrivingChecksStepsAndWheels) {
  auto scene = ParseScene("robots { x: 0 }", "s");
  ASSERT_TRUE(scene.ok());
  EXPECT_FALSE(DriveScene(*scene, 0, 0.1, 0.1).ok());
  EXPECT_FALSE(DriveScene(*scene, kMaxSenseSteps + 1, 0.1, 0.1).ok());
  EXPECT_FALSE(DriveScene(*scene, 10, 0.13, 0.1).ok());
  EXPECT_TRUE(DriveScene(*scene, 10, -0.12, 0.12).ok());
}

TEST(SceneTest, TheExampleSceneLoadsAndReports) {
  const char* source = std::getenv("SHEPHERD_SOURCE_DIR");
  auto scene = LoadSceneFile(std::string(source ? source : ".") + "/configs/scenes/example.txtpb");
  ASSERT_TRUE(scene.ok()) << scene.status();
  auto robots = SenseScene(*scene);
  ASSERT_TRUE(robots.ok()) << robots.status();
  ASSERT_EQ(robots->size(), 4u);
  EXPECT_NEAR((*robots)[0].readings.proximity[0], 0.415, 1e-3);  // what its comment says
  EXPECT_EQ((*robots)[2].readings.proximity[0], 0.0);
  EXPECT_EQ((*robots)[3].readings.ground, sim::FloorColor::kWhite);
  const std::string text = SenseText(*robots);
  EXPECT_NE(text.find("robot 2 sheep"), std::string::npos) << text;
  const std::string json = SenseJson(*robots);
  EXPECT_EQ(json.rfind("{\"robots\":[{\"id\":0,", 0), 0u) << json;
  auto poses = DriveScene(*scene, 3, 0.0, 0.12);
  ASSERT_TRUE(poses.ok());
  EXPECT_EQ(poses->size(), 12u);  // 3 ticks x 4 robots
  EXPECT_EQ(PosesText(*poses).rfind("tick robot x_cm y_cm yaw_deg\n1 0 ", 0), 0u);
}

}  // namespace
}  // namespace shepherd::sense
