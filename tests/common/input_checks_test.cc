// The bounded file reader, UTF-8 and endpoint checks.
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/common/endpoint.h"
#include "shepherd/common/utf8.h"

namespace shepherd {
namespace {

using ::testing::HasSubstr;

TEST(BoundedFileTest, ReadsUpToTheCapAndRefusesPastIt) {
  const std::string path = ::testing::TempDir() + "/bounded.txt";
  std::ofstream(path) << std::string(100, 'a');
  auto ok = ReadBoundedFile(path, "job file", 100);
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(ok->size(), 100u);
  auto over = ReadBoundedFile(path, "job file", 99);
  EXPECT_EQ(over.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(over.status().message()), HasSubstr("cap of 99 bytes"));
}

TEST(BoundedFileTest, AnEndlessDeviceStopsAtTheCap) {
  auto zero = ReadBoundedFile("/dev/zero", "job file");
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(std::string(zero.status().message()),
              HasSubstr("job file '/dev/zero' is longer than the cap of 1 MiB"));
}

TEST(BoundedFileTest, MissingFilesAndFoldersAreNamed) {
  auto missing = ReadBoundedFile("/nonexistent/x", "--shepherd");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(missing.status().message()),
              HasSubstr("--shepherd '/nonexistent/x': no such file"));
  auto folder = ReadBoundedFile("/tmp", "job file");
  EXPECT_THAT(std::string(folder.status().message()), HasSubstr("is a folder"));
}

TEST(Utf8Test, AcceptsWellFormedAndFindsTheFirstBadByte) {
  EXPECT_TRUE(IsValidUtf8("plain ascii"));
  EXPECT_TRUE(IsValidUtf8("h\xc3\xa9las \xe2\x82\xac \xf0\x9f\x90\x91"));  // é € 🐑
  EXPECT_EQ(FirstInvalidUtf8Byte("ab\xff"), 2u);
  EXPECT_EQ(FirstInvalidUtf8Byte("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8Byte("x\xed\xa0\x80"), 1u);     // a surrogate
  EXPECT_EQ(FirstInvalidUtf8Byte("\xf4\x90\x80\x80"), 0u);  // past U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8Byte("\xe2\x82"), 0u);          // cut short
}

TEST(EndpointTest, AcceptsTheFormsZeroMqBindsAndRefusesTheRest) {
  for (const char* good : {"tcp://127.0.0.1:5555", "tcp://*:5555", "tcp://0.0.0.0:*",
                           "tcp://[::1]:80", "tcp://127.0.0.1:0", "tcp://host.example:65535", "ipc:///tmp/m",
                           "inproc://x", "tcp://eth0;10.0.0.1:5555"}) {
    EXPECT_TRUE(ValidateEndpoint(good).ok()) << good;
  }
  for (const char* bad : {"garbage", "", "tcp://", "tcp://host", "tcp://:5555",
                          "tcp://host:70000", "tcp://host:abc", "ipc://",
                          "udp://host:5"}) {
    EXPECT_FALSE(ValidateEndpoint(bad).ok()) << bad;
  }
  EXPECT_THAT(std::string(ValidateEndpoint("garbage").message()),
              HasSubstr("'garbage' is not an endpoint (tcp://HOST:PORT"));
}

}  // namespace
}  // namespace shepherd
