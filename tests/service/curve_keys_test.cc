// CURVE key files of the service (docs/security.md): writing, loading and refusing them, the
// allowed folder and its roles, loopback endpoints, and what a master refuses or warns about at
// start.
#include "shepherd/curve/curve.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "curve_test_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "src/server_security.h"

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

// --- what a master refuses or warns about at start ---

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

}  // namespace
}  // namespace shepherd::service
