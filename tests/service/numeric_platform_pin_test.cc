#include "src/numeric_platform_pin.h"

#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "shepherd/service/job_store.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

constexpr const char* kFma = "glibc 2.36, maths fma, probe 1";
constexpr const char* kSse2 = "glibc 2.36, maths sse2, probe 2";

std::unique_ptr<JobStore> OpenStore(const std::string& dir) {
  auto store = JobStore::Open(dir + "/jobs.db");
  EXPECT_TRUE(store.ok()) << store.status();
  return std::move(*store);
}

TEST(NumericPlatformPinTest, TheFirstNamedPlatformIsPinnedAndOthersAreRefused) {
  const std::string dir = test::TempDir("pin");
  auto store = OpenStore(dir);
  NumericPlatformPin pin(*store);
  ASSERT_TRUE(pin.Restore(0).ok());
  EXPECT_EQ(pin.Refusal(""), std::nullopt);  // unnamed: joins, pins nothing
  EXPECT_EQ(pin.pinned(), "");
  EXPECT_EQ(pin.Refusal(kFma), std::nullopt);
  EXPECT_EQ(pin.Refusal(kFma), std::nullopt);
  const std::optional<std::string> refused = pin.Refusal(kSse2);
  ASSERT_TRUE(refused.has_value());
  EXPECT_NE(refused->find("numeric platform 'glibc 2.36, maths sse2, probe 2' differs"),
            std::string::npos) << *refused;
  EXPECT_EQ(refused->find('\n'), std::string::npos);
  EXPECT_EQ(pin.Refusal(""), std::nullopt);
}

TEST(NumericPlatformPinTest, ThePinHoldsAcrossARestartWhileJobsAreUnfinished) {
  const std::string dir = test::TempDir("pin");
  {
    auto store = OpenStore(dir);
    NumericPlatformPin pin(*store);
    ASSERT_TRUE(pin.Restore(0).ok());
    EXPECT_EQ(pin.Refusal(kFma), std::nullopt);
  }
  {
    auto store = OpenStore(dir);
    NumericPlatformPin pin(*store);
    ASSERT_TRUE(pin.Restore(2).ok());  // two unfinished jobs resumed
    EXPECT_EQ(pin.pinned(), kFma);
    EXPECT_TRUE(pin.Refusal(kSse2).has_value());
    EXPECT_EQ(pin.Refusal(kFma), std::nullopt);
  }
  {
    auto store = OpenStore(dir);
    NumericPlatformPin pin(*store);
    ASSERT_TRUE(pin.Restore(0).ok());  // every job finished: the pin is dropped
    EXPECT_EQ(pin.pinned(), "");
    EXPECT_EQ(pin.Refusal(kSse2), std::nullopt);  // and the next platform pinned, saved
  }
  auto store = OpenStore(dir);
  NumericPlatformPin pin(*store);
  ASSERT_TRUE(pin.Restore(1).ok());
  EXPECT_EQ(pin.pinned(), kSse2);
}

TEST(NumericPlatformPinTest, SettingsRoundTripAndDelete) {
  const std::string dir = test::TempDir("pin");
  auto store = OpenStore(dir);
  EXPECT_EQ(*store->LoadSetting("x"), std::nullopt);
  ASSERT_TRUE(store->SaveSetting("x", std::string("a\0b", 3)).ok());
  ASSERT_TRUE(store->SaveSetting("x", std::string("second")).ok());
  EXPECT_EQ(*store->LoadSetting("x"), std::optional<std::string>("second"));
  ASSERT_TRUE(store->SaveSetting("x", std::nullopt).ok());
  EXPECT_EQ(*store->LoadSetting("x"), std::nullopt);
}

}  // namespace
}  // namespace shepherd::service
