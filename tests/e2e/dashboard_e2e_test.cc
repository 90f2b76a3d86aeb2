// `shepherd dashboard` in headless Chromium against a real shepherd-master and shepherd-worker
// with CURVE: the dashboard has its own client key; the page, opened once, shows the job's
// progress advancing (server-sent events, no reload), its worker, the best design drawn as SVG,
// and serves the downloads. Fails without Chromium (label "chromium", tests/CMakeLists.txt).
// SHEPHERD_DASHBOARD_SCREENSHOT=FILE also keeps the screenshot (docs/dashboard.png).
#include <cstdlib>
#include <fstream>
#include <regex>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "gtest/gtest.h"
#include "headless_browser.h"
#include "process.h"
#include "shepherd/common/evaluations_csv.h"

namespace shepherd::e2e {
namespace {

using namespace std::chrono_literals;

std::string TempDir() { return UniqueTempDir("dashboard"); }

// Short missions, so that one worker thread finishes a few evaluations a second.
const char* kJob = R"(name: "dashboard-e2e"
method: METHOD_PISTACCHIO
scenario: "herding-c2"
budget: 2016
seed: 4
simulation { control_steps: 300 }
)";

// The port in the dashboard's first line "dashboard: http://127.0.0.1:PORT/ ...", or 0.
int DashboardPort(const std::string& log) {
  for (int i = 0; i < 500; ++i) {
    std::smatch m;
    const std::string text = ReadAll(log);
    static const std::regex kLine("dashboard: http://127\\.0\\.0\\.1:([0-9]+)/");
    if (std::regex_search(text, m, kLine)) return std::stoi(m[1]);
    std::this_thread::sleep_for(20ms);
  }
  return 0;
}

TEST(DashboardE2eTest, ThePageFollowsAJobLiveOverCurve) {
  const char* chromium = std::getenv("SHEPHERD_CHROMIUM");
  ASSERT_TRUE(chromium != nullptr && std::filesystem::exists(chromium))
      << "chromium not found at configure time (scripts/install-deps.sh --with-extras)";
  const std::string dir = TempDir();
  const std::string keys = dir + "/keys", allowed = dir + "/allowed";
  for (const char* name : {"master", "worker", "alice", "dash"}) {
    CommandResult r = RunCli(std::string("keygen --out ") + keys + " --name " + name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  std::filesystem::create_directories(allowed + "/workers");
  std::filesystem::create_directories(allowed + "/clients");
  std::filesystem::copy_file(keys + "/worker.pub", allowed + "/workers/worker.pub");
  std::filesystem::copy_file(keys + "/alice.pub", allowed + "/clients/alice.pub");
  std::filesystem::copy_file(keys + "/dash.pub", allowed + "/clients/dash.pub");

  MasterEndpoints ep;
  auto master = StartMaster(dir + "/state", "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep,
                            {"--curve-secret-key", keys + "/master.key", "--curve-allowed-dir",
                             allowed});
  ASSERT_FALSE(ep.listen.empty());
  const std::string master_pub = keys + "/master.pub";
  std::ofstream(dir + "/job.txtpb") << kJob;
  CommandResult submit = RunCli("submit " + dir + "/job.txtpb --master " + ep.listen +
                                " --curve-master-key " + master_pub + " --curve-key " + keys +
                                "/alice.key");
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  ASSERT_EQ(Trim(submit.output), "1");

  const std::string log = dir + "/dashboard.log";
  Process dashboard({CliBinary(), "dashboard", "--master", ep.listen, "--listen", "127.0.0.1:0",
                     "--curve-master-key", master_pub, "--curve-key", keys + "/dash.key"},
                    log);
  const int port = DashboardPort(log);
  ASSERT_GT(port, 0) << ReadAll(log);
  const std::string url = "http://127.0.0.1:" + std::to_string(port);

  testing::HeadlessBrowser browser;
  ASSERT_TRUE(browser.Start(chromium, dir + "/profile", 1280, 900, dir + "/chromium.log").ok());
  ASSERT_TRUE(browser.Open(url + "/").ok());
  // No worker yet: the job is queued (JOB_QUEUED), and the page says so.
  const std::string state_cell =
      "(() => { const r = document.querySelector('#job-1'); return r ? r.cells[2].textContent : ''; })()";
  std::string shown;
  for (const auto until = std::chrono::steady_clock::now() + 30s; std::chrono::steady_clock::now() < until;) {
    auto cell = browser.Evaluate(state_cell);
    ASSERT_TRUE(cell.ok()) << cell.status();
    if (!cell->empty()) {
      shown = *cell;
      break;
    }
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_EQ(shown, "queued") << ReadAll(log);
  auto worker = StartWorker(ep.listen, 1, dir + "/worker.log",
                            {"--curve-master-key", master_pub, "--curve-key", keys + "/worker.key"});
  // "first-results events results" of job 1's row, as the page now shows it.
  const std::string probe =
      "(() => { const r = document.querySelector('#job-1'); return r ? "
      "[r.dataset.firstResults, document.body.dataset.events, r.dataset.results].join(' ') : ''; })()";
  long first = -1, first_events = -1, results = -1, events = -1;
  const auto deadline = std::chrono::steady_clock::now() + 90s;
  while (std::chrono::steady_clock::now() < deadline) {
    auto seen = browser.Evaluate(probe);
    ASSERT_TRUE(seen.ok()) << seen.status();
    std::vector<std::string> f = absl::StrSplit(*seen, ' ');
    if (f.size() == 3) {
      long a = 0, b = 0, c = 0;
      ASSERT_TRUE(absl::SimpleAtoi(f[0], &a) && absl::SimpleAtoi(f[1], &b) &&
                  absl::SimpleAtoi(f[2], &c)) << *seen;
      if (first < 0) first = a, first_events = b;
      EXPECT_EQ(a, first) << "the page was reloaded";
      results = c, events = b;
      if (results >= first + 20 && events >= first_events + 3) break;
    }
    std::this_thread::sleep_for(200ms);
  }
  ASSERT_GE(first, 0) << "job 1 never appeared on the page; " << ReadAll(log);
  EXPECT_GE(results, first + 20) << "the progress did not advance";
  EXPECT_GE(events, first_events + 3) << "fewer than 3 server-sent events";
  const std::string running = browser.Evaluate(state_cell).value_or("");
  EXPECT_TRUE(running == "running" || running == "done") << running;

  // The worker came after the page: it shows at the feed's next poll of the workers.
  absl::StatusOr<std::string> state;
  for (const auto until = std::chrono::steady_clock::now() + 30s; std::chrono::steady_clock::now() < until;) {
    state = browser.Evaluate("document.getElementById('state').textContent");
    ASSERT_TRUE(state.ok());
    if (state->find("1 workers") != std::string::npos) break;
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_NE(state->find("1 workers"), std::string::npos) << *state;
  auto workers = browser.Evaluate("document.querySelectorAll('#workers tr').length");
  EXPECT_EQ(*workers, "1");
  // The best design drawn by Graphviz in the dashboard: an <img> whose SVG loaded.
  std::string drawn;
  for (int i = 0; i < 300 && drawn != "true"; ++i) {
    drawn = browser.Evaluate("(() => { const i = document.querySelector('#design img'); "
                             "return !!i && i.complete && i.naturalWidth > 50; })()")
                .value_or("");
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(drawn, "true");
  auto svg = browser.Evaluate("fetch('/jobs/1/design.svg').then(r => r.text())");
  ASSERT_TRUE(svg.ok());
  EXPECT_NE(svg->find("<svg"), std::string::npos);
  EXPECT_NE(svg->find("class=\"node\""), std::string::npos) << "states drawn as nodes";
  auto design = browser.Evaluate("fetch('/jobs/1/design.txt').then(r => r.text())");
  EXPECT_EQ(design->rfind("--nstates ", 0), 0u) << *design;
  auto csv = browser.Evaluate("fetch('/jobs/1/evaluations.csv').then(r => r.text())");
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(csv->rfind(std::string(EvaluationsCsvHeader()), 0), 0u) << csv->substr(0, 200);
  EXPECT_GT(std::count(csv->begin(), csv->end(), '\n'), first + 20);
  auto missing = browser.Evaluate("fetch('/jobs/99/design.txt').then(r => r.status)");
  EXPECT_EQ(*missing, "404");

  ASSERT_TRUE(browser.Screenshot(dir + "/dashboard.png").ok());
  if (const char* keep = std::getenv("SHEPHERD_DASHBOARD_SCREENSHOT")) {
    std::filesystem::copy_file(dir + "/dashboard.png", keep,
                               std::filesystem::copy_options::overwrite_existing);
  }
}

TEST(DashboardE2eTest, RefusesABadListenAddressInOneLine) {
  CommandResult r = RunCli("dashboard --master tcp://127.0.0.1:1 --listen nowhere");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("--listen"), std::string::npos) << r.output;
  // A port another dashboard holds: refused, not shared.
  const std::string dir = TempDir();
  const std::string log = dir + "/first.log";
  Process first({CliBinary(), "dashboard", "--master", "tcp://127.0.0.1:1", "--listen",
                 "127.0.0.1:0"}, log);
  const int port = DashboardPort(log);
  ASSERT_GT(port, 0) << ReadAll(log);
  CommandResult second = RunCli("dashboard --master tcp://127.0.0.1:1 --listen 127.0.0.1:" +
                                std::to_string(port));
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("cannot listen on 127.0.0.1:" + std::to_string(port)),
            std::string::npos) << second.output;
}

}  // namespace
}  // namespace shepherd::e2e
