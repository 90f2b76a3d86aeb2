#include "shepherd/irace/parameter_space.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "shepherd/irace/expression.h"
#include "gtest/gtest.h"

namespace shepherd {
namespace {

using ::testing::HasSubstr;

// irace's own template (templates/parameters.txt.tmpl), with its comment style.
constexpr char kIraceTemplate[] = R"(## A comment
# 1:            2:                   3: 4:      5:
param1          "--param1 "          i  (1, 10) | mode %in% c("x1", "x2")
param2          "--param2 "          i  (1, 10) | mode %in% c("x1", "x3") && real > 2.5 && real <= 3.5
mode            "--"                 c  ("x1" ,"x2", "x3")
real            "--paramreal="       r  (1.5, 4.5)
mutation        "--mutation="        o  ("none", "very low", "low", "medium", "high", "very high", "all")
#unused         "-u "                c  (1, 2, 10, 20)
)";

TEST(ParameterSpaceTest, ParsesIraceTemplateAndReordersByDependency) {
  auto space = ParameterSpace::ParseIrace(kIraceTemplate);
  ASSERT_TRUE(space.ok()) << space.status();
  ASSERT_EQ(space->size(), 5);
  // mode, real and mutation have no condition: level 1, in file order; param1/2 depend on them.
  EXPECT_EQ(space->parameters()[0].name, "mode");
  EXPECT_EQ(space->parameters()[1].name, "real");
  EXPECT_EQ(space->parameters()[2].name, "mutation");
  EXPECT_EQ(space->parameters()[3].name, "param1");
  EXPECT_EQ(space->parameters()[4].name, "param2");
  const Parameter& mutation = space->parameters()[2];
  EXPECT_EQ(mutation.type, ParameterType::kOrdinal);
  ASSERT_EQ(mutation.values.size(), 7u);
  EXPECT_EQ(mutation.values[1], "very low");
  EXPECT_EQ(space->parameters()[1].switch_text, "--paramreal=");
  EXPECT_EQ(space->parameters()[1].lower, 1.5);
  EXPECT_EQ(space->parameters()[1].upper, 4.5);
  EXPECT_EQ(space->NumFreeParameters(), 5);
  EXPECT_EQ(space->IndexOf("param2"), 4);
  EXPECT_EQ(space->IndexOf("nope"), -1);
  EXPECT_THAT(space->parameters()[4].depends, ::testing::ElementsAre(0, 1));
}

TEST(ParameterSpaceTest, ConditionsFollowRSemantics) {
  auto space = ParameterSpace::ParseIrace(kIraceTemplate);
  ASSERT_TRUE(space.ok()) << space.status();
  // mode = x1, real = 3.0, mutation = "low".
  Configuration c = {0, 3.0, 2, kInactive, kInactive};
  EXPECT_TRUE(space->IsActive(3, c));
  EXPECT_TRUE(space->IsActive(4, c));
  c[1] = 2.5;  // real > 2.5 false
  EXPECT_FALSE(space->IsActive(4, c));
  c[0] = 1;  // x2: param1 yes, param2 no
  EXPECT_TRUE(space->IsActive(3, c));
  EXPECT_FALSE(space->IsActive(4, c));
  c[0] = kInactive;  // NA %in% c(...) is FALSE
  EXPECT_FALSE(space->IsActive(3, c));
}

TEST(ParameterSpaceTest, ThreeValuedLogicWithInactiveParameters) {
  auto space = ParameterSpace::ParseIrace(R"(
a "--a " i (1, 4)
b "--b " i (1, 4) | a > 2
t1 "--t1 " c (x) | b > 1 | a == 4
t2 "--t2 " c (x) | b > 1 & a == 3
t3 "--t3 " c (x) | !(b > 1)
t4 "--t4 " c (x) | a - 1 >= 2 && (a %% 2) == 1
t5 "--t5 " c (x) | a != 3 || a %in% c(3, 5)
)");
  ASSERT_TRUE(space.ok()) << space.status();
  auto active = [&](const Configuration& c, const char* name) {
    return space->IsActive(space->IndexOf(name), c);
  };
  Configuration c(space->size(), kInactive);
  c[space->IndexOf("a")] = 4;  // b inactive (NA): NA | TRUE = TRUE
  EXPECT_TRUE(active(c, "t1"));
  EXPECT_FALSE(active(c, "t2"));  // NA & FALSE = FALSE
  EXPECT_FALSE(active(c, "t3"));  // !NA = NA -> false
  EXPECT_FALSE(active(c, "t4"));  // 4 %% 2 = 0
  EXPECT_TRUE(active(c, "t5"));
  c[space->IndexOf("a")] = 3;
  c[space->IndexOf("b")] = 1;
  EXPECT_FALSE(active(c, "t1"));
  EXPECT_FALSE(active(c, "t2"));
  EXPECT_TRUE(active(c, "t3"));
  EXPECT_TRUE(active(c, "t4"));
  EXPECT_TRUE(active(c, "t5"));
}

TEST(ParameterSpaceTest, CategoricalComparesAsStringWithNumbers) {
  auto space = ParameterSpace::ParseIrace(R"(
S "--s " c (0, 1, 6, 8, 9)
R "--r " i (1, 100) | S == 0
C "--c " c (4, 5, 6) | S %in% c(8, 9)
Q "--q " c (4, 5, 6) | S %in% c("8", "9")
)");
  ASSERT_TRUE(space.ok()) << space.status();
  Configuration c(space->size(), kInactive);
  c[0] = 0;  // "0"
  EXPECT_TRUE(space->IsActive(1, c));
  EXPECT_FALSE(space->IsActive(2, c));
  c[0] = 3;  // "8"
  EXPECT_FALSE(space->IsActive(1, c));
  EXPECT_TRUE(space->IsActive(2, c));
  EXPECT_TRUE(space->IsActive(3, c));
}

TEST(ParameterSpaceTest, LogTypesFixedAndDigits) {
  auto space = ParameterSpace::ParseIrace(R"(
lr "--lr=" r,log (0.0012, 1)
n  "--n=" i,log (1, 1024)
f  "--f " c ("only")
x  "--x " r (0.123456, 0.9)
)", 3);
  ASSERT_TRUE(space.ok()) << space.status();
  EXPECT_TRUE(space->parameters()[0].log_scale);
  EXPECT_EQ(space->parameters()[0].type, ParameterType::kReal);
  EXPECT_EQ(space->parameters()[0].lower, 0.001);  // rounded to 3 decimals, as irace does
  EXPECT_TRUE(space->parameters()[1].log_scale);
  EXPECT_EQ(space->parameters()[1].type, ParameterType::kInteger);
  EXPECT_TRUE(space->parameters()[2].fixed);
  EXPECT_EQ(space->NumFreeParameters(), 3);
  EXPECT_DOUBLE_EQ(space->parameters()[3].lower, 0.123);
  EXPECT_DOUBLE_EQ(space->Round(3, 0.45678), 0.457);
  EXPECT_EQ(space->Round(1, 7.4), 7.0);
}

TEST(ParameterSpaceTest, LogDomainMustBePositive) {
  auto space = ParameterSpace::ParseIrace("lr \"--lr=\" r,log (0, 1)\n");
  ASSERT_FALSE(space.ok());
  EXPECT_THAT(space.status().message(), HasSubstr("line 1"));
  EXPECT_THAT(space.status().message(), HasSubstr("positive"));
}

TEST(ParameterSpaceTest, DependentDomain) {
  auto space = ParameterSpace::ParseIrace(R"(
N "--n " i (1, 4)
K "--k " i (0, N - 2) | N > 1
M "--m " r (0, max(1, N / 2))
)");
  ASSERT_TRUE(space.ok()) << space.status();
  Configuration c = {3, kInactive, kInactive};
  EXPECT_EQ(space->Lower(1, c), 0);
  EXPECT_EQ(space->Upper(1, c), 1);
  EXPECT_EQ(space->Upper(2, c), 1.5);
  c[1] = 1;
  c[2] = 1.25;
  EXPECT_TRUE(space->Validate(c).ok());
  c[1] = 2;
  EXPECT_THAT(space->Validate(c).message(), HasSubstr("K"));
  auto parsed = space->FromCommandLine("--n 2 --k 0 --m 1");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_FALSE(space->FromCommandLine("--n 2 --k 1 --m 1").ok());
  EXPECT_THAT(space->ToIrace(), HasSubstr("K \"--k \" i (0, N - 2) | N > 1"));
}

TEST(ParameterSpaceTest, IraceRoundTrip) {
  auto space = ParameterSpace::ParseIrace(kIraceTemplate);
  ASSERT_TRUE(space.ok());
  const std::string text = space->ToIrace();
  auto again = ParameterSpace::ParseIrace(text);
  ASSERT_TRUE(again.ok()) << again.status() << "\n" << text;
  EXPECT_EQ(again->ToIrace(), text);
  ASSERT_EQ(again->size(), space->size());
  for (int k = 0; k < space->size(); ++k) {
    const Parameter& a = space->parameters()[k];
    const Parameter& b = again->parameters()[k];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.switch_text, b.switch_text);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(a.lower, b.lower);
    EXPECT_EQ(a.upper, b.upper);
    EXPECT_EQ(a.condition_text, b.condition_text);
  }
  // The file order is kept when written.
  EXPECT_EQ(text.substr(0, 6), "param1");
}

TEST(ParameterSpaceTest, CommandLineRoundTrip) {
  auto space = ParameterSpace::ParseIrace(kIraceTemplate);
  ASSERT_TRUE(space.ok());
  Configuration c = {0, 3.25, 1, 7, 2};
  ASSERT_TRUE(space->Validate(c).ok()) << space->Validate(c);
  const std::string line = space->ToCommandLine(c);
  EXPECT_EQ(line, "--param1 7 --param2 2 --x1 --paramreal=3.25 --mutation=very low");
  // "very low" contains a space, so it cannot be read back word by word; a simpler value can.
  c[2] = 3;
  auto back = space->FromCommandLine(space->ToCommandLine(c));
  ASSERT_TRUE(back.ok()) << back.status();
  for (int k = 0; k < space->size(); ++k) EXPECT_EQ((*back)[k], c[k]) << k;
}

TEST(ParameterSpaceTest, NumbersPrintLikeIrace) {
  auto space = ParameterSpace::ParseIrace("x \"--x \" r (-100, 100)\n");
  ASSERT_TRUE(space.ok());
  EXPECT_EQ(space->ToCommandLine({0.1 + 0.2}), "--x 0.3");
  EXPECT_EQ(space->ToCommandLine({-12.5}), "--x -12.5");
  EXPECT_EQ(space->ToCommandLine({0.0001}), "--x 0.0001");
  EXPECT_EQ(space->ToCommandLine({50}), "--x 50");
  EXPECT_EQ(space->ToCommandLine({-0.0}), "--x 0");
}

TEST(ParameterSpaceTest, FromCommandLineErrorsNameTheSwitch) {
  auto space = ParameterSpace::ParseIrace(R"(
S "--s " c (0, 1)
R "--r " i (1, 100) | S == 0
P "--p " r (0, 1)
)");
  ASSERT_TRUE(space.ok());
  struct Case {
    const char* line;
    const char* error;
  } cases[] = {
      {"--s 0 --r 5", "'--p' (P) is missing"},
      {"--s 1 --r 5 --p 0.5", "'--r' given but R is not active"},
      {"--s 2 --p 0.5", "'--s': '2' is not one of 0, 1"},
      {"--s 0 --r 5.5 --p 0.5", "'--r': '5.5' is not an integer"},
      {"--s 0 --r 101 --p 0.5", "'--r': 101 is out of [1, 100]"},
      {"--s 0 --r 5 --p abc", "'--p': 'abc' is not a number"},
      {"--s 0 --r 5 --p 0.5 --q 1", "unknown switch '--q'"},
      {"--s 0 --s 0 --r 5 --p 0.5", "'--s' given twice"},
      {"--s 0 --r 5 --p", "'--p' has no value"},
  };
  for (const auto& c : cases) {
    auto r = space->FromCommandLine(c.line);
    ASSERT_FALSE(r.ok()) << c.line;
    EXPECT_THAT(r.status().message(), HasSubstr(c.error)) << c.line;
  }
  EXPECT_TRUE(space->FromCommandLine("--s 0 --r 5 --p 0.5").ok());
  EXPECT_TRUE(space->FromCommandLine("  --p 1   --s 1 ").ok());
}

TEST(ParameterSpaceTest, ValidateNamesTheParameter) {
  auto space = ParameterSpace::ParseIrace(R"(
S "--s " c (0, 1)
R "--r " i (1, 100) | S == 0
)");
  ASSERT_TRUE(space.ok());
  EXPECT_TRUE(space->Validate({0, 5}).ok());
  EXPECT_TRUE(space->Validate({1, kInactive}).ok());
  EXPECT_THAT(space->Validate({1, 5}).message(), HasSubstr("R is inactive"));
  EXPECT_THAT(space->Validate({0, kInactive}).message(), HasSubstr("R is active"));
  EXPECT_THAT(space->Validate({2, kInactive}).message(), HasSubstr("S"));
  EXPECT_THAT(space->Validate({0, 0}).message(), HasSubstr("R"));
  EXPECT_THAT(space->Validate({0}).message(), HasSubstr("1 values"));
  EXPECT_EQ(space->ValueText(1, {1, kInactive}), "NA");
}

TEST(ParameterSpaceTest, ErrorsNameTheLine) {
  struct Case {
    const char* text;
    const char* error;
  } cases[] = {
      {"a \"--a \" i (1, 4)\nb \"--b \" q (1, 2)\n", "line 2: type of 'b'"},
      {"a \"--a \" i (1, 4)\na \"--a \" i (1, 4)\n", "line 2: duplicated parameter name 'a'"},
      {"a --a i (1, 4)\n", "line 1: switch of 'a' must be a double-quoted string"},
      {"a \"--a \" i 1, 4\n", "line 1: domain of 'a' must be a list within parentheses"},
      {"a \"--a \" i (1, 4, 5)\n", "line 1: incorrect numeric range"},
      {"a \"--a \" i (1.5, 4)\n", "must be integers"},
      {"a \"--a \" i (4, 1)\n", "lower bound must be smaller"},
      {"a \"--a \" i (4, 4)\n", "bounds are the same"},
      {"a \"--a \" c (x, y, x)\n", "duplicated value \"x\""},
      {"a \"--a \" c (x, y) b == 1\n", "expected '|' before the condition"},
      {"a \"--a \" c (x, y) |\n", "expected a condition after '|'"},
      {"a \"--a \" c (x, y) | b == \n", "invalid condition of 'a'"},
      {"a \"--a \" c (x, y) | b === 1\n", "invalid condition of 'a'"},
      {"a \"--a \" c (x, y) | foo(b)\n", "unsupported function 'foo'"},
      {"\n\na \"--a \" c (x, y) | b == 1\n", "line 3: 'a' refers to unknown parameter 'b'"},
      {"a \"--a \" c (x) | b == 1\nb \"--b \" c (x) | a == 1\n", "cycle"},
      {"a \"--a \" c (x, y)\nb \"--b \" i (0, a)\n", "depends on non-numerical parameter 'a'"},
      {"# only a comment\n", "defines no parameter"},
      {"a-b \"--a \" i (1, 2)\n", "line 1: parameter name must be alphanumeric"},
  };
  for (const auto& c : cases) {
    auto r = ParameterSpace::ParseIrace(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_THAT(r.status().message(), HasSubstr(c.error)) << c.text;
  }
}

// Found by fuzz/parameter_space_fuzzer (fuzz/regressions/parameter_space/): a value with a quote
// inside was accepted and written back by ToIrace as text that reads as different values.
TEST(ParameterSpaceTest, RejectsStrayQuotesInValues) {
  for (const char* text : {"m \"--m=\" o (none, H\"v-ery high\", all)\n",
                           "m \"--m=\" c (a, \"b)\n", "m \"--m=\" c (a\"b\")\n"}) {
    auto r = ParameterSpace::ParseIrace(text);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_THAT(r.status().message(), HasSubstr("of parameter 'm' has a stray double quote"))
        << text;
  }
  // Quoted values still read as before, and round-trip.
  auto space = ParameterSpace::ParseIrace("m \"--m=\" o (\"very low\", low, \"a,b\")\n");
  ASSERT_TRUE(space.ok()) << space.status();
  EXPECT_THAT(space->parameters()[0].values, ::testing::ElementsAre("very low", "low", "a,b"));
  auto again = ParameterSpace::ParseIrace(space->ToIrace());
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->parameters()[0].values, space->parameters()[0].values);
}

// Found by fuzz/parameter_space_fuzzer: numbers of 1e63 and more were cut short when written
// (a fixed 64-byte buffer), so ToIrace and command lines gave another number.
TEST(ParameterSpaceTest, WritesHugeNumbersInFull) {
  auto space = ParameterSpace::ParseIrace(
      "n \"--n \" i (2999, 093310e00133)\n"
      "x \"--x \" r (0, 1e300)\n");
  ASSERT_TRUE(space.ok()) << space.status();
  EXPECT_EQ(space->parameters()[0].upper, 9.331e137);
  const std::string written = space->ToIrace();
  auto again = ParameterSpace::ParseIrace(written);
  ASSERT_TRUE(again.ok()) << again.status() << "\n" << written;
  EXPECT_EQ(again->parameters()[0].upper, 9.331e137) << written;
  EXPECT_EQ(again->parameters()[1].upper, 1e300) << written;
  EXPECT_EQ(again->ToIrace(), written);
  // Fixed notation with every digit of the double (as R's sprintf-based format prints it).
  const std::string line = space->ToCommandLine({3, 1e300});
  ASSERT_EQ(line.rfind("--n 3 --x ", 0), 0u) << line;
  const std::string digits = line.substr(10);
  EXPECT_EQ(digits.size(), 301u) << line;
  EXPECT_EQ(std::strtod(digits.c_str(), nullptr), 1e300) << line;
}

// Found by fuzz/parameter_space_fuzzer: thousands of nested parentheses in a domain or a
// condition overflowed the stack of the recursive expression parser.
TEST(ParameterSpaceTest, RefusesExpressionsNestedTooDeeply) {
  for (const std::string& deep :
       {std::string(5000, '(') + "1" + std::string(5000, ')'), std::string(5000, '!') + "TRUE",
        std::string(5000, '-') + "1", "max(" + std::string(5000, '(') + "1"}) {
    auto bound = ParameterSpace::ParseIrace("n \"--n \" i (0, 4)\nk \"--k \" i (0, " + deep +
                                            ")\n");
    ASSERT_FALSE(bound.ok());
    EXPECT_THAT(bound.status().message(), HasSubstr("nested too deeply"));
    auto condition =
        ParameterSpace::ParseIrace("n \"--n \" i (0, 4)\nk \"--k \" i (0, 1) | " + deep + "\n");
    ASSERT_FALSE(condition.ok());
    EXPECT_THAT(condition.status().message(), HasSubstr("nested too deeply"));
  }
  // Reasonable nesting still parses.
  auto ok = ParameterSpace::ParseIrace("n \"--n \" i (0, 4)\nk \"--k \" i (0, " +
                                       std::string(50, '(') + "n + 1" + std::string(50, ')') +
                                       ") | !!(n > 1)\n");
  EXPECT_TRUE(ok.ok()) << ok.status();
}

// IsActive reads a truth table for conditions over one categorical/ordinal or small integer
// parameter, and evaluates the tree otherwise: both must give the tree's answer (Expression
// evaluates the tree) for every value, out-of-range and fractional values and NA included.
TEST(ParameterSpaceTest, TabulatedConditionsAgreeWithTheTree) {
  constexpr char kSpace[] = R"(
s   "--s "  c  (0, 1, 6, 8, 9)
o   "--o "  o  (low, mid, high)
n   "--n "  i  (1, 4)
w   "--w "  i  (-3, 300)
r   "--r "  r  (0, 1)
a   "--a "  i  (1, 2)  | s == "6"
b   "--b "  i  (1, 2)  | s %in% c("8", "9")
c   "--c "  i  (1, 2)  | !(s != "1") | s == "0"
d   "--d "  i  (1, 2)  | n > 1 & n <= 3
e   "--e "  i  (1, 2)  | o >= "low"
f   "--f "  i  (1, 2)  | n %in% c(2, 4)
g   "--g "  i  (1, 2)  | w > 7
h   "--h "  i  (1, 2)  | r > 0.5
k   "--k "  i  (1, 2)  | s == "6" & n > 2
)";
  auto space = ParameterSpace::ParseIrace(kSpace);
  ASSERT_TRUE(space.ok()) << space.status();
  const std::vector<double> probes = {kInactive, -1, -0.5, 0, 0.5, 1, 1.5, 2, 3, 4, 5, 7, 8,
                                      299, 300, 301, 1e9};
  for (int i = 0; i < space->size(); ++i) {
    const Parameter& p = space->parameters()[i];
    if (!p.condition) continue;
    auto tree = Expression::Parse(p.condition_text, *space);
    ASSERT_TRUE(tree.ok()) << tree.status();
    for (double x : probes) {
      for (double y : probes) {
        Configuration c(space->size(), kInactive);
        for (int v : p.depends) c[v] = v == p.depends.front() ? x : y;
        EXPECT_EQ(space->IsActive(i, c), tree->Truth(*space, c) == 1)
            << p.name << " | " << p.condition_text << " at " << x << ", " << y;
      }
    }
  }
}

// Dependent bounds over one small integer parameter are tabulated too: the same numbers as
// evaluating the expression, for tabulated values, others, and NA.
TEST(ParameterSpaceTest, TabulatedBoundsAgreeWithTheExpression) {
  auto space = ParameterSpace::ParseIrace(R"(
n   "--n "  i  (1, 4)
x   "--x "  i  (0, n - 2)
y   "--y "  r  (n / 4, max(n, 2) * 1.5)
)");
  ASSERT_TRUE(space.ok()) << space.status();
  const int n = space->IndexOf("n"), x = space->IndexOf("x"), y = space->IndexOf("y");
  for (double v : {1.0, 2.0, 3.0, 4.0, 0.0, 2.5, 7.0, -3.0}) {
    Configuration c(space->size(), kInactive);
    c[n] = v;
    EXPECT_EQ(space->Lower(x, c), 0) << v;
    EXPECT_EQ(space->Upper(x, c), std::floor(v - 2)) << v;
    EXPECT_EQ(space->Lower(y, c), v / 4) << v;
    EXPECT_EQ(space->Upper(y, c), std::max(v, 2.0) * 1.5) << v;
  }
  Configuration inactive(space->size(), kInactive);
  EXPECT_TRUE(std::isnan(space->Upper(x, inactive)));
  EXPECT_TRUE(std::isnan(space->Lower(y, inactive)));
}

}  // namespace
}  // namespace shepherd
