// The replay page in a real browser: headless Chromium (Debian's chromium, installed by
// scripts/install-deps.sh --with-extras) opens the page at a fixed step and takes a screenshot;
// the screenshot must show the arena's floor, its white discs and every robot in its LED
// colour. Without Chromium it fails (never skips): label "chromium", see tests/CMakeLists.txt.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gtest/gtest.h"
#include "png_check.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/replay/replay.h"
#include "shepherd/replay/trace.h"
#include "test_util.h"

namespace shepherd::experiment {
namespace {

// Found at configure time (tests/CMakeLists.txt, SHEPHERD_CHROMIUM; the test is labelled
// "chromium"): a machine without it fails this test rather than skipping it.
std::string Chromium() {
  const char* path = std::getenv("SHEPHERD_CHROMIUM");
  return path != nullptr && std::filesystem::exists(path) ? path : "";
}

TEST(Browser, ScreenshotShowsTheArenaAndTheRobots) {
  const std::string chromium = Chromium();
  ASSERT_FALSE(chromium.empty())
      << "chromium not found at configure time (scripts/install-deps.sh --with-extras, then "
         "re-run cmake; `ctest -LE chromium` leaves this test out)";
  auto scenario = shepherd::ParseScenario("herding-c1");
  ASSERT_TRUE(scenario.ok());
  // Shepherds that stop and show magenta; the sheep show yellow until they reach white floor.
  const char* controller = "--nstates 1 --s0 1 --cle0 5";
  auto factory = control::MakeShepherdFactory(controller, *scenario);
  ASSERT_TRUE(factory.ok());
  sim::SimulationSettings settings;
  settings.control_steps = 100;
  auto trace = RecordEpisode(*scenario, settings, 5, *factory, controller);
  ASSERT_TRUE(trace.ok()) << trace.status();

  const auto dir = testing::TempFolder("browser");
  const auto page = dir / "replay.html";
  std::ofstream(page) << RenderReplayHtml(*trace);
  const auto png = dir / "shot.png";
  const std::string command =
      chromium + " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                 "--disable-background-networking --disable-component-update --disable-sync "
                 "--user-data-dir=" + (dir / "profile").string() + " --screenshot=" + png.string() +
      " --window-size=1100,760 'file://" + page.string() + "#step=50' > " + (dir / "chromium.log").string() +
      " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::ReadFile(dir / "chromium.log");
  const testing::Image image = testing::DecodePng(testing::ReadFile(png));
  ASSERT_EQ(image.error, "");
  EXPECT_EQ(image.width, 1100);
  EXPECT_EQ(image.height, 760);
  // The arena (radius about 0.98 m at 300 px/m) is mostly gray floor and four white discs.
  EXPECT_GT(image.CountNear("#b4b4b4", 3), 100000);
  EXPECT_GT(image.CountNear("#ffffff", 3), 4 * 0.8 * 3.14159 * 90 * 90);
  // Robots: discs of radius 10.5 px, about 250 px of fill each inside their rings.
  const int magenta = image.CountNear(LedColor(sim::Led::kMagenta), 12);
  const int yellow = image.CountNear(LedColor(sim::Led::kYellow), 12);
  EXPECT_GT(magenta, 5 * 150) << "5 magenta shepherds";
  EXPECT_LT(magenta, 5 * 400);
  EXPECT_GT(yellow, 8 * 150) << "10 yellow sheep (a few may have reached white floor)";
  EXPECT_LT(yellow, 10 * 400 + 2000);  // plus the legend's swatches
  // Black rings of the shepherds.
  EXPECT_GT(image.CountNear("#000000", 30), 5 * 40);
}

}  // namespace
}  // namespace shepherd::experiment
