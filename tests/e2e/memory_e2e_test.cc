// The master gives memory back after connection storms (its RSS returns to
// within 50 MB of its idle size). Loopback, connection_storm (this folder).
#include <fstream>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

long RssMb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long kb = -1;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> kb;
      break;
    }
  }
  return kb / 1024;
}

TEST(MemoryE2eTest, RssReturnsNearIdleAfterConnectionStorms) {
  // Old code: 11 MB idle, 146, 219 and 266 MB after three storms (never given back).
  const auto dir = std::filesystem::temp_directory_path() /
                   ("shepherd-memory-" + std::to_string(getpid()));
  MasterEndpoints ep;
  auto master = StartMaster((dir / "state").string(), "tcp://127.0.0.1:*", "tcp://127.0.0.1:*",
                            &ep);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const long idle = RssMb(master->pid());
  ASSERT_GT(idle, 0);
  long peak = 0;
  for (int storm = 0; storm < 3; ++storm) {
    Process client({BinaryDir() + "/tests/e2e/connection_storm", ep.listen, "5000", "1"},
                   (dir / "storm.log").string());
    ASSERT_EQ(client.Wait(std::chrono::seconds(60)), 0);
    peak = std::max(peak, RssMb(master->pid()));
  }
  long after = RssMb(master->pid());
  for (int i = 0; i < 150 && after > idle + 50; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    after = RssMb(master->pid());
  }
  EXPECT_LE(after, idle + 50) << "idle " << idle << " MB, peak " << peak << " MB";
  EXPECT_TRUE(master->Running());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shepherd::e2e
