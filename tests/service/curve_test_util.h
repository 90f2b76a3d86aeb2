// Shared by the CURVE tests of the service (curve_keys_test.cc, curve_master_test.cc,
// curve_wire_test.cc): a capture of the process's log lines and a ring of key files in a fresh
// temp directory. Test code only; not thread-safe except CapturingSink.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/curve/curve.h"
#include "shepherd/protocol.pb.h"
#include "spdlog/sinks/base_sink.h"
#include "spdlog/spdlog.h"
#include "test_util.h"

namespace shepherd::service::test {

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

inline std::shared_ptr<CapturingSink> CaptureLog() {
  static std::shared_ptr<CapturingSink> sink = [] {
    auto s = std::make_shared<CapturingSink>();
    spdlog::default_logger()->sinks().push_back(s);  // before any thread of the tests logs
    return s;
  }();
  return sink;
}

inline CurveKeyPair MakeKeys(const std::string& dir, const std::string& name) {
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
    const std::string root = TempDir("curve");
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

inline MasterOptions CurveMasterOptions(const KeyRing& ring) {
  MasterOptions o = FastMasterOptions(TempDir("curve-master"));
  o.curve = ring.Server();
  return o;
}

inline proto::Envelope ListJobs() {
  proto::Envelope e;
  e.mutable_list_jobs();
  return e;
}

// Copies keys/NAME.pub into allowed/SUBFOLDER/.
inline void Allow(const KeyRing& ring, const std::string& name, const std::string& subfolder) {
  const std::string folder = ring.allowed + "/" + subfolder;
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(ring.keys + "/" + name + ".pub", folder + "/" + name + ".pub");
}

}  // namespace shepherd::service::test
