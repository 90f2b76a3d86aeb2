#include "shepherd/common/seeds.h"

#include <set>

#include "gtest/gtest.h"

namespace shepherd {
namespace {

TEST(SeedsTest, DerivationIsAPureFunction) {
  EXPECT_EQ(DeriveSeed(123, "noise", 4), DeriveSeed(123, "noise", 4));
}

TEST(SeedsTest, PurposeIndexAndParentAllMatter) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t parent : {0ull, 1ull, 2ull}) {
    for (const char* purpose : {"placement", "noise", "controller"}) {
      for (std::uint64_t i = 0; i < 50; ++i) seen.insert(DeriveSeed(parent, purpose, i));
    }
  }
  EXPECT_EQ(seen.size(), 3u * 3u * 50u);
}

TEST(SeedsTest, SeedsFitInADouble) {
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const auto s = DeriveSeed(~0ull, "run", i);
    EXPECT_LT(s, 1ull << 53);
    EXPECT_EQ(static_cast<std::uint64_t>(static_cast<double>(s)), s);
  }
}

}  // namespace
}  // namespace shepherd
