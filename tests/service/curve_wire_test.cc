// The bytes on the wire between the service's processes, seen through a recording TCP proxy:
// plain text without CURVE, encrypted with it (docs/security.md).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "curve_test_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/curve/curve.h"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::Not;
using test::Allow;
using test::CaptureLog;
using test::CurveMasterOptions;
using test::KeyRing;
using test::ListJobs;
using test::MakeKeys;

// --- what travels on the wire ---

// Accepts on a loopback port, connects each connection to `target_port` and copies bytes both
// ways, recording all of them.
class RecordingProxy {
 public:
  explicit RecordingProxy(int target_port) : target_port_(target_port) {
    listener_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
    EXPECT_EQ(listen(listener_, 16), 0);
    socklen_t len = sizeof(addr);
    getsockname(listener_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this] { Loop(); });
  }
  ~RecordingProxy() {
    stop_ = true;
    thread_.join();
    for (auto [a, b] : pairs_) {
      close(a);
      close(b);
    }
    close(listener_);
  }
  std::string endpoint() const { return "tcp://127.0.0.1:" + std::to_string(port_); }
  std::string Captured() {
    std::lock_guard<std::mutex> lock(mu_);
    return captured_;
  }

 private:
  void Loop() {
    while (!stop_) {
      std::vector<pollfd> fds = {{listener_, POLLIN, 0}};
      for (auto [a, b] : pairs_) {
        fds.push_back({a, POLLIN, 0});
        fds.push_back({b, POLLIN, 0});
      }
      if (poll(fds.data(), fds.size(), 50) <= 0) continue;
      if (fds[0].revents & POLLIN) {
        int in = accept(listener_, nullptr, nullptr);
        int out = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        addr.sin_port = htons(static_cast<std::uint16_t>(target_port_));
        if (in >= 0 && connect(out, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0) {
          pairs_.push_back({in, out});
        } else {
          close(in);
          close(out);
        }
        continue;  // the fd list changed
      }
      for (std::size_t i = 0; i < pairs_.size(); ++i) {
        for (int side = 0; side < 2; ++side) {
          if (!(fds[1 + 2 * i + side].revents & (POLLIN | POLLHUP | POLLERR))) continue;
          const int from = side == 0 ? pairs_[i].first : pairs_[i].second;
          const int to = side == 0 ? pairs_[i].second : pairs_[i].first;
          char buffer[65536];
          const ssize_t n = read(from, buffer, sizeof(buffer));
          if (n <= 0) {
            shutdown(to, SHUT_RDWR);
            continue;
          }
          {
            std::lock_guard<std::mutex> lock(mu_);
            captured_.append(buffer, static_cast<std::size_t>(n));
          }
          for (ssize_t sent = 0; sent < n;) {
            const ssize_t w = write(to, buffer + sent, static_cast<std::size_t>(n - sent));
            if (w <= 0) break;
            sent += w;
          }
        }
      }
    }
  }

  int target_port_;
  int listener_ = -1;
  int port_ = 0;
  std::vector<std::pair<int, int>> pairs_;
  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::string captured_;
  std::thread thread_;
};

int PortOf(const std::string& endpoint) {
  return std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
}

// Runs a job whose name is distinctive with the client and the worker both going through the
// proxy; returns the captured bytes and the best design's controller (an FSM-like string the
// master sent to the worker).
std::pair<std::string, std::string> CaptureAJob(const KeyRing* ring, const std::string& name) {
  MasterOptions o = test::FastMasterOptions(test::TempDir("curve-wire"));
  if (ring) o.curve = ring->Server();
  test::MasterThread master(o);
  RecordingProxy proxy(PortOf(master.endpoint()));
  worker::WorkerOptions wo = test::FastWorkerOptions(proxy.endpoint(), 2, 4);
  if (ring) wo.curve = ring->Client("worker");
  test::WorkerThread worker(wo);
  Client client(proxy.endpoint(), 3000, ring ? ring->Client("alice") : CurveClientKeys{});
  proto::JobSpec spec = test::SyntheticJob(60, 11);
  spec.set_name(name);
  const std::uint64_t job = test::Submit(client, spec);
  proto::JobStatus status = test::WaitForJob(client, job, 20s);
  EXPECT_EQ(status.state(), proto::JOB_DONE);
  EXPECT_EQ(status.name(), name);  // the name came back through the proxy, too
  return {proxy.Captured(), status.best().controller()};
}

TEST(CurveWireTest, TrafficIsNotPlainTextWithCurveAndIsWithout) {
  const std::string name = "job-name-9f27c1-distinctive";
  // The control: without CURVE the recorder sees the job's name and the controllers.
  auto [plain, plain_controller] = CaptureAJob(nullptr, name);
  ASSERT_FALSE(plain_controller.empty());
  EXPECT_THAT(plain, HasSubstr(name));
  EXPECT_THAT(plain, HasSubstr(plain_controller));
  EXPECT_THAT(plain, HasSubstr("synthetic"));
  KeyRing ring;
  auto [encrypted, controller] = CaptureAJob(&ring, name);
  ASSERT_FALSE(controller.empty());
  EXPECT_GT(encrypted.size(), 1000u);  // it did carry the job
  EXPECT_THAT(encrypted, HasSubstr("CURVE"));  // the (plain) ZMTP greeting names the mechanism
  EXPECT_THAT(encrypted, Not(HasSubstr(name)));
  EXPECT_THAT(encrypted, Not(HasSubstr(controller)));
  EXPECT_THAT(encrypted, Not(HasSubstr("synthetic")));
}

}  // namespace
}  // namespace shepherd::service
