// irace's forbidden configurations (forbidden.h) over the one expression language: the same
// decisions as irace 3.5's checkForbidden on 300 configurations irace drew
// (tests/irace/forbidden_irace/decisions.R made the reference), and the file's format.
#include <fstream>
#include <sstream>

#include "gtest/gtest.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/irace/expression.h"
#include "shepherd/irace/forbidden.h"

namespace shepherd {
namespace {

std::string Read(const std::string& path) {  // relative to the source folder (ctest runs there)
  auto text = ReadBoundedFile(path, "test data");
  EXPECT_TRUE(text.ok()) << text.status();
  return text.ok() ? *text : "";
}

TEST(ForbiddenTest, DecidesAsIrace) {
  auto space = ParameterSpace::ParseIrace(Read("bench/synthetic/mixed8.txt"));
  ASSERT_TRUE(space.ok()) << space.status();
  auto expressions = ForbiddenConfigurations::ReadFile(Read("tests/irace/forbidden_irace/forbidden.txt"), *space);
  ASSERT_TRUE(expressions.ok()) << expressions.status();
  ASSERT_EQ(expressions->size(), 6u);
  auto rules = ForbiddenConfigurations::Parse(*expressions, *space);
  ASSERT_TRUE(rules.ok()) << rules.status();
  std::istringstream table(Read("tests/irace/forbidden_irace/decisions.txt"));
  std::string line;
  std::getline(table, line);  // algo temp pop mut tabu ls iters level decision
  const std::vector<std::string> names = {"algo", "temp", "pop", "mut", "tabu", "ls", "iters", "level"};
  int rows = 0, forbidden = 0;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string command, value;
    for (const std::string& name : names) {
      fields >> value;
      if (value == "NA") continue;
      command += (command.empty() ? "--" : " --") + name + " " + value;
    }
    std::string decision;
    fields >> decision;
    auto config = space->FromCommandLine(command);
    ASSERT_TRUE(config.ok()) << config.status() << ": " << command;
    EXPECT_EQ(rules->Forbids(*space, *config), decision == "forbidden") << "row " << rows + 1 << ": " << line;
    ++rows;
    forbidden += decision == "forbidden" ? 1 : 0;
  }
  EXPECT_EQ(rows, 300);
  EXPECT_EQ(forbidden, 113);  // irace's count: both decisions are exercised
}

TEST(ForbiddenTest, TheFileFormatAndItsErrors) {
  auto space = ParameterSpace::ParseIrace("a \"-a \" c (x, y)\nn \"-n \" i (1, 9) | a == \"x\"\n");
  ASSERT_TRUE(space.ok()) << space.status();
  auto read = ForbiddenConfigurations::ReadFile("# a comment\n\n  a == \"y\" | a == \"#\"  # a quoted '#' is kept\nn > 4\n", *space);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(*read, (std::vector<std::string>{"a == \"y\" | a == \"#\"", "n > 4"}));
  auto rules = ForbiddenConfigurations::Parse(*read, *space);
  ASSERT_TRUE(rules.ok());
  const Configuration inactive_n = *space->FromCommandLine("-a y");
  ASSERT_NE(rules->Forbidding(*space, inactive_n), nullptr);
  EXPECT_EQ(rules->Forbidding(*space, inactive_n)->text(), "a == \"y\" | a == \"#\"");
  EXPECT_FALSE(rules->Forbids(*space, *space->FromCommandLine("-a x -n 4")));
  EXPECT_TRUE(rules->Forbids(*space, *space->FromCommandLine("-a x -n 5")));
  // An inactive parameter is NA, and NA forbids nothing (irace keeps is.na(e) | !e).
  auto na = ForbiddenConfigurations::Parse({"n > 4 | a == \"x\"", "n < 100"}, *space);
  ASSERT_TRUE(na.ok());
  EXPECT_FALSE(na->Forbids(*space, inactive_n));
  EXPECT_TRUE(ForbiddenConfigurations().empty());

  EXPECT_EQ(ForbiddenConfigurations::ReadFile("n > 1\n\nm == 2\n", *space).status().message(),
            "line 3: unknown parameter 'm' in 'm == 2'");
  EXPECT_FALSE(ForbiddenConfigurations::ReadFile("n >\n", *space).ok());
  EXPECT_EQ(ForbiddenConfigurations::Parse({"n > 1", "(n"}, *space).status().message().substr(0, 31),
            "forbidden expression 2 ('(n'): ");
  EXPECT_FALSE(Expression::Parse("a = 1", *space).ok());
}

}  // namespace
}  // namespace shepherd
