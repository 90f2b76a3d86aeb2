// CURVE security of the service (docs/security.md), in one process: key files, a master whose
// sockets are CURVE servers with a ZAP handler, workers and clients with allowed, unknown or no
// keys, the status socket, and the bytes on the wire seen through a recording TCP proxy.
#include "shepherd/curve/curve.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <fstream>
#include <mutex>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/status.pb.h"
#include "spdlog/sinks/base_sink.h"
#include "spdlog/spdlog.h"
#include "src/server_security.h"
#include "test_util.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::Not;

// Every log line of the process, for the assertions on what the master logged.
class CapturingSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  bool Contains(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& line : lines_) {
      if (line.find(text) != std::string::npos) return true;
    }
    return false;
  }
  std::string All() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string all;
    for (const std::string& line : lines_) all += line + "\n";
    return all;
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    lines_.emplace_back(msg.payload.data(), msg.payload.size());
  }
  void flush_() override {}

 private:
  std::vector<std::string> lines_;
};

std::shared_ptr<CapturingSink> CaptureLog() {
  static std::shared_ptr<CapturingSink> sink = [] {
    auto s = std::make_shared<CapturingSink>();
    spdlog::default_logger()->sinks().push_back(s);  // before any thread of the tests logs
    return s;
  }();
  return sink;
}

CurveKeyPair MakeKeys(const std::string& dir, const std::string& name) {
  auto keys = GenerateCurveKeyPair();
  EXPECT_TRUE(keys.ok()) << keys.status();
  EXPECT_TRUE(WriteCurveKeyFiles(dir, name, *keys, false).ok());
  return *keys;
}

// keys/: master, alice, worker, mallory (each NAME.key + NAME.pub); allowed/: alice.pub and
// worker.pub only.
struct KeyRing {
  std::string keys, allowed;
  CurveKeyPair master, alice, worker, mallory;

  KeyRing() {
    const std::string root = test::TempDir("curve");
    keys = root + "/keys";
    allowed = root + "/allowed";
    master = MakeKeys(keys, "master");
    alice = MakeKeys(keys, "alice");
    worker = MakeKeys(keys, "worker");
    mallory = MakeKeys(keys, "mallory");
    std::filesystem::create_directories(allowed);
    std::filesystem::copy_file(keys + "/alice.pub", allowed + "/alice.pub");
    std::filesystem::copy_file(keys + "/worker.pub", allowed + "/worker.pub");
  }
  CurveServerKeys Server() const { return {keys + "/master.key", allowed}; }
  CurveClientKeys Client(const std::string& name) const {
    auto k = LoadCurveClientKeys(keys + "/master.pub", keys + "/" + name + ".key");
    EXPECT_TRUE(k.ok()) << k.status();
    return *k;
  }
};

MasterOptions CurveMasterOptions(const KeyRing& ring) {
  MasterOptions o = test::FastMasterOptions(test::TempDir("curve-master"));
  o.curve = ring.Server();
  return o;
}

proto::Envelope ListJobs() {
  proto::Envelope e;
  e.mutable_list_jobs();
  return e;
}

// --- key files ---

TEST(CurveKeysTest, WrittenFilesLoadBackAndTheSecretIsPrivate) {
  const std::string dir = test::TempDir("keygen") + "/sub";
  CurveKeyPair keys = MakeKeys(dir, "node-1");
  EXPECT_EQ(keys.public_key.size(), kCurveKeyChars);
  EXPECT_EQ(keys.secret_key.size(), kCurveKeyChars);
  auto pair = LoadCurveKeyPair(dir + "/node-1.key");
  ASSERT_TRUE(pair.ok()) << pair.status();
  EXPECT_EQ(pair->public_key, keys.public_key);
  EXPECT_EQ(pair->secret_key, keys.secret_key);
  auto pub = LoadCurvePublicKey(dir + "/node-1.pub");
  ASSERT_TRUE(pub.ok()) << pub.status();
  EXPECT_EQ(*pub, keys.public_key);
  std::ifstream in(dir + "/node-1.pub");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, Not(HasSubstr(keys.secret_key)));
  struct stat info {};
  ASSERT_EQ(stat((dir + "/node-1.key").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  // Two key pairs differ.
  EXPECT_NE(MakeKeys(dir, "node-2").public_key, keys.public_key);
}

TEST(CurveKeysTest, RefusesToOverwriteWithoutForce) {
  const std::string dir = test::TempDir("keygen");
  CurveKeyPair first = MakeKeys(dir, "a");
  auto second = GenerateCurveKeyPair();
  ASSERT_TRUE(second.ok());
  absl::Status st = WriteCurveKeyFiles(dir, "a", *second, false);
  EXPECT_TRUE(absl::IsAlreadyExists(st)) << st;
  EXPECT_THAT(std::string(st.message()), HasSubstr("--force"));
  EXPECT_EQ(LoadCurveKeyPair(dir + "/a.key")->public_key, first.public_key);
  ASSERT_TRUE(WriteCurveKeyFiles(dir, "a", *second, true).ok());
  EXPECT_EQ(LoadCurveKeyPair(dir + "/a.key")->public_key, second->public_key);
  EXPECT_TRUE(absl::IsInvalidArgument(WriteCurveKeyFiles(dir, "../evil", *second, false)));
  EXPECT_TRUE(absl::IsInvalidArgument(WriteCurveKeyFiles(dir, "", *second, false)));
}

TEST(CurveKeysTest, BadFilesGiveOneClearError) {
  auto a = GenerateCurveKeyPair();
  auto b = GenerateCurveKeyPair();
  ASSERT_TRUE(a.ok() && b.ok());
  auto error = [](const std::string& text, bool need_secret) {
    auto keys = ParseCurveKeyFile(text, "k.key", need_secret);
    EXPECT_FALSE(keys.ok()) << text;
    return std::string(keys.status().message());
  };
  EXPECT_THAT(error("public-key = short\n", false), HasSubstr("k.key:1: public-key is not a 40"));
  EXPECT_THAT(error("# c\n\nprivate = x\n", false), HasSubstr("k.key:3: expected 'public-key"));
  EXPECT_THAT(error("", false), HasSubstr("no public-key line"));
  EXPECT_THAT(error(FormatCurveKeyFile(*a, false), true), HasSubstr("no secret-key line"));
  EXPECT_THAT(error("public-key = " + a->public_key + "\nsecret-key = " + b->secret_key + "\n",
                    true),
              HasSubstr("does not belong"));
  EXPECT_THAT(error(FormatCurveKeyFile(*a, true) + "public-key = " + a->public_key + "\n", true),
              HasSubstr("given twice"));
  // A key containing characters outside Z85 (40 characters, but not a key).
  EXPECT_THAT(error("public-key = " + std::string(40, '~') + "\n", false),
              HasSubstr("not a 40-character Z85 key"));
  auto missing = LoadCurveKeyPair("/nonexistent/x.key");
  EXPECT_FALSE(missing.ok());
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("/nonexistent/x.key"));
  // Both client files or neither.
  EXPECT_TRUE(LoadCurveClientKeys("", "").ok());
  EXPECT_FALSE(LoadCurveClientKeys("", "").value().enabled());
  EXPECT_THAT(std::string(LoadCurveClientKeys("m.pub", "").status().message()),
              HasSubstr("--curve-key"));
  EXPECT_THAT(std::string(LoadCurveClientKeys("", "c.key").status().message()),
              HasSubstr("--curve-master-key"));
}

TEST(CurveKeysTest, LoopbackEndpoints) {
  for (const char* ep : {"tcp://127.0.0.1:5555", "tcp://127.1.2.3:*", "tcp://localhost:5555",
                         "tcp://[::1]:5555", "ipc:///tmp/shepherd", "inproc://x"}) {
    EXPECT_TRUE(IsLoopbackEndpoint(ep)) << ep;
  }
  for (const char* ep : {"tcp://0.0.0.0:5555", "tcp://*:5555", "tcp://10.0.0.2:5555",
                         "tcp://eth0:5555", "tcp://127.0.0.1.example.org:5555",
                         "tcp://[::]:5555", "tcp://master.example.org:5555"}) {
    EXPECT_FALSE(IsLoopbackEndpoint(ep)) << ep;
  }
}

TEST(CurveMasterTest, BadServerKeysAreRefusedAtStart) {
  KeyRing ring;
  auto create = [&](CurveServerKeys keys) {
    MasterOptions o = test::FastMasterOptions(test::TempDir("curve-bad"));
    o.curve = keys;
    auto m = Master::Create(o);
    EXPECT_FALSE(m.ok());
    return m.ok() ? std::string() : std::string(m.status().message());
  };
  EXPECT_THAT(create({ring.keys + "/master.pub", ring.allowed}),
              HasSubstr("curve.secret_key_file: " + ring.keys + "/master.pub: no secret-key"));
  EXPECT_THAT(create({ring.keys + "/master.key", ""}), HasSubstr("curve.allowed_keys_dir"));
  EXPECT_THAT(create({"", ring.allowed}), HasSubstr("curve.secret_key_file"));
  EXPECT_THAT(create({ring.keys + "/master.key", ring.keys + "/nope"}),
              HasSubstr("curve.allowed_keys_dir: cannot read"));
  std::ofstream(ring.allowed + "/broken.pub") << "public-key = nonsense\n";
  EXPECT_THAT(create(ring.Server()), HasSubstr("broken.pub:1"));
}

TEST(CurveMasterTest, WarnsWhenOpenBeyondLoopback) {
  auto log = CaptureLog();
  {
    test::MasterThread loopback(test::FastMasterOptions(test::TempDir("open-lo")));
  }
  EXPECT_FALSE(log->Contains("reachable from other machines"));
  MasterOptions o = test::FastMasterOptions(test::TempDir("open-any"));
  o.status_endpoint = "tcp://0.0.0.0:*";
  {
    test::MasterThread open(o);
  }
  EXPECT_TRUE(log->Contains("tcp://0.0.0.0:* is reachable from other machines and CURVE is off"))
      << log->All();
  EXPECT_FALSE(log->Contains("tcp://127.0.0.1:* is reachable"));
}

// --- the master with CURVE ---

TEST(CurveMasterTest, AllowedWorkerAndClientRunAJob) {
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 1);
  wo.curve = ring.Client("worker");
  test::WorkerThread worker(wo);
  Client client(master.endpoint(), 3000, ring.Client("alice"));
  const std::uint64_t job = test::Submit(client, test::SyntheticJob(120, 5));
  ASSERT_NE(job, 0u);
  proto::JobStatus status = test::WaitForJob(client, job, 20s);
  EXPECT_EQ(status.state(), proto::JOB_DONE);
  EXPECT_EQ(status.results(), 120);
  EXPECT_GE(worker.evaluations_run(), 120);
}

TEST(CurveMasterTest, ClientsWithoutAnAllowedKeyAreRefusedAndSubmitNothing) {
  auto log = CaptureLog();
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = test::SyntheticJob(50, 1);

  Client no_key(master.endpoint(), 1000);
  auto plain = no_key.Call(submit);
  ASSERT_FALSE(plain.ok());
  EXPECT_TRUE(absl::IsUnavailable(plain.status())) << plain.status();
  EXPECT_THAT(std::string(plain.status().message()), HasSubstr("give --curve-master-key"));

  Client unknown(master.endpoint(), 1000, ring.Client("mallory"));
  auto refused = unknown.Call(submit);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(absl::IsUnavailable(refused.status())) << refused.status();
  EXPECT_THAT(std::string(refused.status().message()), HasSubstr("refused this peer's CURVE key"));

  // A client that knows a wrong master key cannot talk either.
  CurveClientKeys wrong = ring.Client("alice");
  wrong.server_public_key = ring.mallory.public_key;
  Client wrong_master(master.endpoint(), 500, wrong);
  EXPECT_FALSE(wrong_master.Call(submit).ok());

  // An unknown worker gets no work and is not listed.
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 1, 2);
  wo.curve = ring.Client("mallory");
  test::WorkerThread intruder(wo);

  Client alice(master.endpoint(), 3000, ring.Client("alice"));
  auto jobs = alice.Call(ListJobs());
  ASSERT_TRUE(jobs.ok()) << jobs.status();
  EXPECT_EQ(jobs->list_jobs_reply().jobs_size(), 0);
  std::this_thread::sleep_for(300ms);  // the intruder has had time to say hello
  proto::Envelope list_workers;
  list_workers.mutable_list_workers();
  auto workers = alice.Call(list_workers);
  ASSERT_TRUE(workers.ok());
  EXPECT_EQ(workers->list_workers_reply().workers_size(), 0);
  EXPECT_EQ(intruder.evaluations_run(), 0);

  // Logged: who was refused (address and key), and the peer without CURVE.
  EXPECT_TRUE(log->Contains("refused 127.0.0.1: its CURVE public key " + ring.mallory.public_key +
                            " is not in " + ring.allowed))
      << log->All();
  // (Its address is read when the connection is accepted: best effort, not asserted.)
  EXPECT_TRUE(log->Contains(" on " + master.endpoint() + ": ")) << log->All();
  EXPECT_TRUE(log->Contains("does not speak CURVE")) << log->All();
}

TEST(CurveMasterTest, KeysAddedToTheAllowedFolderCountWithoutARestart) {
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  Client before(master.endpoint(), 400, ring.Client("mallory"));
  EXPECT_FALSE(before.Call(ListJobs()).ok());
  std::filesystem::copy_file(ring.keys + "/mallory.pub", ring.allowed + "/mallory.pub");
  std::this_thread::sleep_for(1100ms);  // the folder is re-read at most once a second
  Client after(master.endpoint(), 3000, ring.Client("mallory"));
  EXPECT_TRUE(after.Call(ListJobs()).ok());
  std::filesystem::remove(ring.allowed + "/alice.pub");
  std::this_thread::sleep_for(1100ms);
  Client removed(master.endpoint(), 400, ring.Client("alice"));
  EXPECT_FALSE(removed.Call(ListJobs()).ok());
}

// The ZAP User-Id of a connection is the name of its allowed .pub file: a ROUTER set up as the
// master sets up its own sees it on every message (the property per-client limits read).
TEST(CurveMasterTest, TheAllowedKeysNameIsTheUserId) {
  KeyRing ring;
  zmq::context_t context;
  std::unique_ptr<ServerSecurity> security;  // outlives the socket
  zmq::socket_t router(context, zmq::socket_type::router);
  router.set(zmq::sockopt::linger, 0);
  auto started = ServerSecurity::Start(context, ring.Server(), {{&router, "tcp://127.0.0.1:*"}});
  ASSERT_TRUE(started.ok()) << started.status();
  security = std::move(*started);
  router.bind("tcp://127.0.0.1:*");
  zmq::socket_t dealer(context, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  ASSERT_TRUE(ApplyCurveClient(dealer.handle(), ring.Client("alice")).ok());
  dealer.connect(router.get(zmq::sockopt::last_endpoint));
  dealer.send(zmq::str_buffer("hello"));
  router.set(zmq::sockopt::rcvtimeo, 3000);
  std::vector<zmq::message_t> parts;
  ASSERT_TRUE(zmq::recv_multipart(router, std::back_inserter(parts)));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].to_string(), "hello");
  EXPECT_STREQ(parts[1].gets("User-Id"), "alice");
}

TEST(CurveMasterTest, StatusEventsOnlyReachAllowedSubscribers) {
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 3);
  wo.curve = ring.Client("worker");
  test::WorkerThread worker(wo);
  zmq::context_t context;
  auto subscriber = [&](const CurveClientKeys* keys) {
    auto sub = std::make_unique<zmq::socket_t>(context, zmq::socket_type::sub);
    sub->set(zmq::sockopt::linger, 0);
    if (keys) {
      EXPECT_TRUE(ApplyCurveClient(sub->handle(), *keys).ok());
    }
    sub->set(zmq::sockopt::subscribe, "");
    sub->connect(master.status_endpoint());
    return sub;
  };
  const CurveClientKeys alice = ring.Client("alice");
  const CurveClientKeys mallory = ring.Client("mallory");
  auto allowed = subscriber(&alice);
  auto unknown = subscriber(&mallory);
  auto plain = subscriber(nullptr);
  int got[3] = {0, 0, 0};
  zmq::socket_t* subs[3] = {allowed.get(), unknown.get(), plain.get()};
  bool done = false;
  std::uint64_t job = 0;
  // Receives on all three until `until` holds or `timeout` passes.
  auto receive = [&](auto until, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline && !until()) {
      zmq::pollitem_t items[3];
      for (int i = 0; i < 3; ++i) items[i] = {subs[i]->handle(), 0, ZMQ_POLLIN, 0};
      zmq::poll(items, 3, 50ms);
      for (int i = 0; i < 3; ++i) {
        if (!(items[i].revents & ZMQ_POLLIN)) continue;
        std::vector<zmq::message_t> parts;
        if (!zmq::recv_multipart(*subs[i], std::back_inserter(parts),
                                 zmq::recv_flags::dontwait)) {
          continue;
        }
        ++got[i];
        proto::StatusEvent event;
        if (i == 0 && job != 0 && parts.size() == 2 &&
            event.ParseFromArray(parts[1].data(), static_cast<int>(parts[1].size())) &&
            event.has_job() && event.job().job_id() == job &&
            event.job().state() == proto::JOB_DONE) {
          done = true;
        }
      }
    }
  };
  // First the master's beat (every second) reaches the allowed subscriber: it is connected.
  receive([&] { return got[0] > 0; }, 5000ms);
  ASSERT_GT(got[0], 0) << "the allowed subscriber received nothing";
  Client client(master.endpoint(), 3000, alice);
  job = test::Submit(client, test::SyntheticJob(200, 9));
  receive([&] { return done; }, 20000ms);
  EXPECT_TRUE(done) << "the allowed subscriber did not see the job end";
  EXPECT_GT(got[0], 1);
  EXPECT_EQ(got[1], 0) << "a subscriber with an unknown key received status events";
  EXPECT_EQ(got[2], 0) << "a subscriber without a key received status events";
}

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

namespace shepherd::service {
namespace {

// The limits and CURVE together: with keys, a client is its key's name, so two clients on one
// host (one IP address) have an allowance each, and the refusal names the key.
TEST(CurveMasterTest, ThePerClientLimitCountsPerKey) {
  KeyRing ring;
  std::filesystem::copy_file(ring.keys + "/mallory.pub", ring.allowed + "/mallory.pub");
  MasterOptions options = CurveMasterOptions(ring);
  options.max_open_jobs_per_client = 2;
  test::MasterThread master(options);  // no workers: submitted jobs stay open
  Client alice(master.endpoint(), 3000, ring.Client("alice"));
  Client mallory(master.endpoint(), 3000, ring.Client("mallory"));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = test::SyntheticJob(50, 1);
  ASSERT_TRUE(alice.Call(submit).ok());
  ASSERT_TRUE(alice.Call(submit).ok());
  auto third = alice.Call(submit);
  ASSERT_FALSE(third.ok());
  EXPECT_TRUE(absl::IsResourceExhausted(third.status())) << third.status();
  EXPECT_THAT(std::string(third.status().message()), HasSubstr("client alice has 2 open jobs"));
  // Same address, another key: its own allowance.
  EXPECT_TRUE(mallory.Call(submit).ok());
  EXPECT_TRUE(mallory.Call(submit).ok());
  EXPECT_FALSE(mallory.Call(submit).ok());
  auto jobs = alice.Call(ListJobs());
  ASSERT_TRUE(jobs.ok());
  ASSERT_EQ(jobs->list_jobs_reply().jobs_size(), 4);
  EXPECT_EQ(jobs->list_jobs_reply().jobs(0).owner(), "alice");
  EXPECT_EQ(jobs->list_jobs_reply().jobs(3).owner(), "mallory");
}


// --- roles: workers/ and clients/ ---

// Copies keys/NAME.pub into allowed/SUBFOLDER/.
void Allow(const KeyRing& ring, const std::string& name, const std::string& subfolder) {
  const std::string folder = ring.allowed + "/" + subfolder;
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(ring.keys + "/" + name + ".pub", folder + "/" + name + ".pub");
}

TEST(CurveKeysTest, AnAllowedKeyTakesItsRoleFromItsFolder) {
  KeyRing ring;  // alice.pub and worker.pub at the top
  MakeKeys(ring.keys, "node");
  MakeKeys(ring.keys, "carol");
  Allow(ring, "node", "workers");
  Allow(ring, "carol", "clients");
  std::filesystem::create_directories(ring.allowed + "/other");  // not a role: not read
  std::filesystem::copy_file(ring.keys + "/mallory.pub", ring.allowed + "/other/mallory.pub");
  auto allowed = LoadAllowedKeys(ring.allowed);
  ASSERT_TRUE(allowed.ok()) << allowed.status();
  std::map<std::string, std::string> role_of;
  for (const auto& [key, who] : *allowed) role_of[who.name] = PeerRoleName(who.role);
  EXPECT_EQ(role_of, (std::map<std::string, std::string>{
                         {"alice", "any"}, {"worker", "any"}, {"node", "worker"}, {"carol", "client"}}));
  // One key in two folders is an error naming both files.
  std::filesystem::copy_file(ring.keys + "/alice.pub", ring.allowed + "/clients/alice-again.pub");
  auto twice = LoadAllowedKeys(ring.allowed);
  ASSERT_FALSE(twice.ok());
  EXPECT_THAT(std::string(twice.status().message()),
              HasSubstr("clients/alice-again.pub holds the same key as " + ring.allowed + "/alice.pub"));
}

TEST(CurveMasterTest, RolesLimitWhatAKeyMayDo) {
  auto log = CaptureLog();
  KeyRing ring;
  MakeKeys(ring.keys, "node");
  MakeKeys(ring.keys, "carol");
  Allow(ring, "node", "workers");
  Allow(ring, "carol", "clients");
  test::MasterThread master(CurveMasterOptions(ring));

  // A worker key runs evaluations of a client key's job.
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 1);
  wo.curve = ring.Client("node");
  test::WorkerThread node(wo);
  Client carol(master.endpoint(), 3000, ring.Client("carol"));
  const std::uint64_t job = test::Submit(carol, test::SyntheticJob(60, 4));
  ASSERT_NE(job, 0u);
  EXPECT_EQ(test::WaitForJob(carol, job, 20s).state(), proto::JOB_DONE);
  EXPECT_GE(node.evaluations_run(), 60);

  // The worker key may not act as a client: not submit, list, read or cancel.
  Client as_client(master.endpoint(), 3000, ring.Client("node"));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = test::SyntheticJob(50, 1);
  auto submitted = as_client.Call(submit);
  ASSERT_FALSE(submitted.ok());
  EXPECT_TRUE(absl::IsPermissionDenied(submitted.status())) << submitted.status();
  EXPECT_THAT(std::string(submitted.status().message()), HasSubstr("'node' is a worker key"));
  EXPECT_TRUE(absl::IsPermissionDenied(as_client.Call(ListJobs()).status()));
  proto::Envelope cancel;
  cancel.mutable_cancel_job()->set_job_id(job);
  EXPECT_TRUE(absl::IsPermissionDenied(as_client.Call(cancel).status()));
  auto jobs = carol.Call(ListJobs());
  ASSERT_TRUE(jobs.ok());
  EXPECT_EQ(jobs->list_jobs_reply().jobs_size(), 1);  // nothing was submitted by node

  // The client key may not run as a worker: the worker stops with the reason, having run nothing.
  worker::WorkerOptions fake = test::FastWorkerOptions(master.endpoint(), 1, 2);
  fake.curve = ring.Client("carol");
  test::WorkerThread impostor(fake);
  const std::uint64_t second = test::Submit(carol, test::SyntheticJob(40, 5));
  ASSERT_NE(second, 0u);
  std::optional<absl::Status> exit = impostor.WaitForExit(5000ms);
  ASSERT_TRUE(exit.has_value()) << "a worker with a client key kept running";
  EXPECT_TRUE(absl::IsPermissionDenied(*exit)) << *exit;
  EXPECT_THAT(std::string(exit->message()), HasSubstr("'carol' is a client key"));
  EXPECT_EQ(impostor.evaluations_run(), 0);
  EXPECT_EQ(test::WaitForJob(carol, second, 20s).state(), proto::JOB_DONE);
  proto::Envelope list_workers;
  list_workers.mutable_list_workers();
  auto workers = carol.Call(list_workers);
  ASSERT_TRUE(workers.ok());
  EXPECT_EQ(workers->list_workers_reply().workers_size(), 1);
  EXPECT_TRUE(log->Contains("is a client key (clients/carol.pub)")) << log->All();
}

TEST(CurveMasterTest, ClientKeysCancelOnlyTheirOwnJobs) {
  KeyRing ring;  // alice at the top of the folder
  MakeKeys(ring.keys, "carol");
  MakeKeys(ring.keys, "dave");
  Allow(ring, "carol", "clients");
  Allow(ring, "dave", "clients");
  test::MasterThread master(CurveMasterOptions(ring));  // no workers: jobs stay open
  Client carol(master.endpoint(), 3000, ring.Client("carol"));
  Client dave(master.endpoint(), 3000, ring.Client("dave"));
  Client alice(master.endpoint(), 3000, ring.Client("alice"));
  const std::uint64_t first = test::Submit(carol, test::SyntheticJob(50, 1));
  const std::uint64_t second = test::Submit(carol, test::SyntheticJob(50, 2));
  ASSERT_NE(first, 0u);
  ASSERT_NE(second, 0u);
  auto cancel = [](Client& client, std::uint64_t job) {
    proto::Envelope e;
    e.mutable_cancel_job()->set_job_id(job);
    return client.Call(e);
  };
  auto refused = cancel(dave, first);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(absl::IsPermissionDenied(refused.status())) << refused.status();
  EXPECT_THAT(std::string(refused.status().message()),
              HasSubstr("job " + std::to_string(first) + " belongs to 'carol'"));
  auto own = cancel(carol, first);
  ASSERT_TRUE(own.ok()) << own.status();
  EXPECT_EQ(own->job_status().state(), proto::JOB_CANCELLED);
  auto by_top_level_key = cancel(alice, second);
  ASSERT_TRUE(by_top_level_key.ok()) << by_top_level_key.status();
  EXPECT_EQ(by_top_level_key->job_status().state(), proto::JOB_CANCELLED);
  EXPECT_TRUE(absl::IsNotFound(cancel(dave, 999).status()));  // unknown stays NotFound
}

TEST(CurveMasterTest, WorkerKeysMayNotReadTheStatusSocket) {
  auto log = CaptureLog();
  KeyRing ring;
  MakeKeys(ring.keys, "node");
  MakeKeys(ring.keys, "carol");
  Allow(ring, "node", "workers");
  Allow(ring, "carol", "clients");
  test::MasterThread master(CurveMasterOptions(ring));
  zmq::context_t context;
  auto subscriber = [&](const std::string& name) {
    auto sub = std::make_unique<zmq::socket_t>(context, zmq::socket_type::sub);
    sub->set(zmq::sockopt::linger, 0);
    EXPECT_TRUE(ApplyCurveClient(sub->handle(), ring.Client(name)).ok());
    sub->set(zmq::sockopt::subscribe, "");
    sub->connect(master.status_endpoint());
    return sub;
  };
  auto carol = subscriber("carol");
  auto node = subscriber("node");
  auto alice = subscriber("alice");  // top of the folder: may do anything
  zmq::socket_t* subs[3] = {carol.get(), node.get(), alice.get()};
  int got[3] = {0, 0, 0};
  // The master beats every second: 3 s give the allowed subscribers several events.
  const auto deadline = std::chrono::steady_clock::now() + 3000ms;
  while (std::chrono::steady_clock::now() < deadline) {
    zmq::pollitem_t items[3];
    for (int i = 0; i < 3; ++i) items[i] = {subs[i]->handle(), 0, ZMQ_POLLIN, 0};
    zmq::poll(items, 3, 50ms);
    for (int i = 0; i < 3; ++i) {
      std::vector<zmq::message_t> parts;
      if ((items[i].revents & ZMQ_POLLIN) &&
          zmq::recv_multipart(*subs[i], std::back_inserter(parts), zmq::recv_flags::dontwait)) {
        ++got[i];
      }
    }
  }
  EXPECT_GT(got[0], 0) << "a client key received no status event";
  EXPECT_GT(got[2], 0) << "a key at the top of the folder received no status event";
  EXPECT_EQ(got[1], 0) << "a worker key received status events";
  EXPECT_TRUE(log->Contains("'node' is a worker key (workers/) and may not read the status socket"))
      << log->All();
}

}  // namespace
}  // namespace shepherd::service
