#include "shepherd/common/seeds.h"

#include <set>
#include <string_view>

#include "gtest/gtest.h"
#include "shepherd/common/fnv1a.h"

namespace shepherd {
namespace {

TEST(SeedsTest, DerivationIsAPureFunction) {
  EXPECT_EQ(DeriveSeed(123, "noise", 4), DeriveSeed(123, "noise", 4));
}

// Known outputs, computed once from the scheme (FNV-1a of the purpose, then MixBits with the
// parent and the index, the low 53 bits): any change of the scheme changes every recorded seed
// of every experiment and fails here.
TEST(SeedsTest, TheSchemeGivesTheseSeeds) {
  EXPECT_EQ(DeriveSeed(0, "placement", 0), 6984164584860780ull);
  EXPECT_EQ(DeriveSeed(1, "noise", 3), 26131581140191ull);
  EXPECT_EQ(DeriveSeed(42, "controller", 7), 1538849257766349ull);
  EXPECT_EQ(DeriveSeed(123456789, "engine", 0), 3909553949173054ull);
  EXPECT_EQ(DeriveSeed(18446744073709551615ull, "run/pistacchio/herding-c2", 9),
            1061640983427758ull);
  EXPECT_EQ(DeriveSeed(7, "assess/aggregation-c1", 0), 8980250681904615ull);
  EXPECT_EQ(DeriveSeed(5, "", 0), 3826195006527738ull);
}

TEST(SeedsTest, Fnv1aIsTheStandardOne) {
  EXPECT_EQ(Fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a("foobar"), 0x85944171f73967e8ull);
  // Hashes go on from a hash: the synthetic evaluator's controller, then instance, from the
  // short basis; a word is its 8 bytes, least significant first.
  EXPECT_EQ(Fnv1a("herding-c2", Fnv1a("--nstates 1", kFnvShortBasis)), 0xcf8455206ef72dafull);
  EXPECT_EQ(Fnv1aWord(0x0123456789abcdefull, kFnvShortBasis), 0xe1b1f298cfb61863ull);
  EXPECT_EQ(Fnv1aWord(0x0123456789abcdefull, kFnvOffsetBasis),
            Fnv1a(std::string_view("\xef\xcd\xab\x89\x67\x45\x23\x01", 8)));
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
