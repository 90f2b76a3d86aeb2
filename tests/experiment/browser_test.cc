// The replay page in a real browser: headless Chromium (Debian's chromium, installed by
// scripts/install-deps.sh --with-extras) opens the page at a fixed step and takes a screenshot;
// the screenshot must show the arena's floor, its white discs and every robot in its LED
// colour. Without Chromium it fails (never skips): label "chromium", see tests/CMakeLists.txt.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "../e2e/headless_browser.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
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

// The page's controls in a live tab (DevTools protocol, tests/e2e/headless_browser.h): robot
// ids drawn, a click on a robot shows what the trace recorded for it at that step, the wheel
// zooms about the pointer and a drag pans.
TEST(Browser, ZoomPanIdsAndAClickShowsWhatARobotSensed) {
  const std::string chromium = Chromium();
  ASSERT_FALSE(chromium.empty()) << "chromium not found at configure time";
  auto scenario = shepherd::ParseScenario("herding-c1");
  ASSERT_TRUE(scenario.ok());
  const char* controller = "--nstates 2 --s0 1 --cle0 5 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 "
                           "--s1 0 --rwm1 10 --cle1 4 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.5";
  auto factory = control::MakeShepherdFactory(controller, *scenario);
  ASSERT_TRUE(factory.ok()) << factory.status();
  sim::SimulationSettings settings;
  settings.control_steps = 100;
  auto trace = RecordEpisode(*scenario, settings, 5, *factory, controller);
  ASSERT_TRUE(trace.ok()) << trace.status();
  ASSERT_EQ(trace->sensed.size(), trace->steps.size());
  const auto dir = testing::TempFolder("browser-controls");
  const auto page = dir / "replay.html";
  std::ofstream(page) << RenderReplayHtml(*trace);

  shepherd::testing::HeadlessBrowser browser;
  ASSERT_TRUE(browser.Start(chromium, (dir / "profile").string(), 1100, 760,
                            (dir / "chromium.log").string()).ok());
  ASSERT_TRUE(browser.Open("file://" + page.string() + "#step=50").ok());
  std::string ids;
  for (int i = 0; i < 100 && ids != "15"; ++i) {
    ids = browser.Evaluate("document.querySelectorAll('#ids text').length").value_or("");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(ids, "15") << "one id per robot";
  EXPECT_EQ(*browser.Evaluate("document.querySelector('#ids text').textContent"), "0");

  // Click each of robot 0 (a shepherd) and robot 7 (a sheep) where the page drew it.
  for (int robot : {0, 7}) {
    auto at = browser.Evaluate(absl::StrFormat(
        "(() => { const b = document.getElementById('robot-%d').getBoundingClientRect(); "
        "return (b.left + b.width / 2) + ' ' + (b.top + b.height / 2); })()", robot));
    ASSERT_TRUE(at.ok()) << at.status();
    std::vector<std::string> xy = absl::StrSplit(*at, ' ');
    ASSERT_EQ(xy.size(), 2u);
    const std::string hit = browser.Evaluate(absl::StrFormat(
        "(() => { const e = document.elementFromPoint(%s, %s); return e ? e.id || e.tagName : 'none'; })()",
        xy[0], xy[1])).value_or("");
    EXPECT_EQ(hit, absl::StrCat("robot-", robot)) << "at " << *at;
    ASSERT_TRUE(browser.Click(std::stod(xy[0]), std::stod(xy[1])).ok());
    const std::string shown =
        browser.Evaluate("document.getElementById('inspect').textContent").value_or("");
    const RobotSensed& sensed = trace->sensed[50][robot];
    const bool shepherd = robot < trace->shepherds;
    EXPECT_NE(shown.find(absl::StrCat("robot", robot, shepherd ? " (shepherd)" : " (sheep)",
                                      ", step 50")), std::string::npos) << shown;
    const char* leds[] = {"off", "cyan", "magenta", "yellow"};
    EXPECT_NE(shown.find(absl::StrCat("LED", leds[static_cast<int>(trace->steps[50][robot].led)])),
              std::string::npos) << shown;
    std::string proximity;
    for (double p : sensed.in.proximity) {
      absl::StrAppend(&proximity, proximity.empty() ? "" : " ",
                      absl::StrFormat("%.2f", std::lround(p * 100) / 100.0));
    }
    EXPECT_NE(shown.find("proximity" + proximity), std::string::npos) << shown;
    const char* grounds[] = {"black", "gray", "white"};
    EXPECT_NE(shown.find(absl::StrCat("ground", grounds[static_cast<int>(sensed.in.ground)])),
              std::string::npos) << shown;
    if (shepherd) {
      ASSERT_GE(sensed.fsm_state, 0);
      EXPECT_NE(shown.find(absl::StrCat("FSM stateS", sensed.fsm_state)), std::string::npos) << shown;
    } else {
      EXPECT_EQ(sensed.fsm_state, -1);
      EXPECT_NE(shown.find("FSM statesheep"), std::string::npos) << shown;
    }
  }
  // Both FSM states occur among the shepherds over the episode (the state is recorded per step).
  std::set<int> states;
  for (const auto& step : trace->sensed) states.insert(step[0].fsm_state);
  EXPECT_TRUE(states.count(0) && states.count(1)) << "robot 0 never changed state";

  // Zoom in about the centre, then drag: the viewBox shrinks, then moves.
  const std::string box = "document.getElementById('arena-view').getAttribute('viewBox')";
  const std::string before = *browser.Evaluate(box);
  ASSERT_TRUE(browser.Evaluate(
      "(() => { const s = document.getElementById('arena-view'), r = s.getBoundingClientRect();"
      " s.dispatchEvent(new WheelEvent('wheel', {deltaY: -100, clientX: r.left + r.width / 2,"
      " clientY: r.top + r.height / 2, bubbles: true, cancelable: true})); return 1; })()").ok());
  const std::string zoomed = *browser.Evaluate(box);
  std::vector<std::string> b0 = absl::StrSplit(before, ' '), b1 = absl::StrSplit(zoomed, ' ');
  ASSERT_EQ(b0.size(), 4u);
  ASSERT_EQ(b1.size(), 4u);
  EXPECT_NEAR(std::stod(b1[2]), 0.8 * std::stod(b0[2]), 0.05) << zoomed;
  ASSERT_TRUE(browser.Evaluate(
      "(() => { const s = document.getElementById('arena-view');"
      " s.dispatchEvent(new PointerEvent('pointerdown', {clientX: 300, clientY: 300, bubbles: true}));"
      " window.dispatchEvent(new PointerEvent('pointermove', {clientX: 350, clientY: 300}));"
      " window.dispatchEvent(new PointerEvent('pointerup', {})); return 1; })()").ok());
  std::vector<std::string> b2 = absl::StrSplit(*browser.Evaluate(box), ' ');
  ASSERT_EQ(b2.size(), 4u);
  EXPECT_LT(std::stod(b2[0]), std::stod(b1[0])) << "dragging right moves the view left";
  EXPECT_EQ(b2[2], b1[2]);
}

}  // namespace
}  // namespace shepherd::experiment
