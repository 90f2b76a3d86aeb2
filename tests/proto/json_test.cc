// The one JSON convention of every --json (proto/json): numbers as numbers, 64-bit integers
// included and exact; proto field names; enums by name; unset messages and optionals left out;
// JSON strings escaped; a line any JSON reader parses.
#include "shepherd/json/json.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"
#include "shepherd/job.pb.h"
#include "shepherd/status.pb.h"

namespace shepherd::json {
namespace {

TEST(JsonTest, Int64AndUint64FieldsAreNumbersNotStrings) {
  proto::JobStatus s;
  s.set_job_id(7);
  s.set_state(proto::JOB_QUEUED);
  s.set_budget(8000);
  s.set_created_unix_ms(1765958400123);
  s.set_evaluations_per_second(12.5);
  const std::string out = FromMessage(s);
  EXPECT_EQ(out.find("{\"job_id\":7,\"name\":\"\",\"state\":\"JOB_QUEUED\","), 0u) << out;
  EXPECT_NE(out.find("\"budget\":8000,"), std::string::npos) << out;
  EXPECT_NE(out.find("\"created_unix_ms\":1765958400123,"), std::string::npos) << out;
  EXPECT_NE(out.find("\"evaluations_per_second\":12.5,"), std::string::npos) << out;
  EXPECT_NE(out.find("\"results\":0,"), std::string::npos) << out;  // defaults printed
  EXPECT_EQ(out.find("\"spec\""), std::string::npos) << out;        // unset message left out
  EXPECT_EQ(out.find("\"best\""), std::string::npos) << out;
  EXPECT_EQ(out.find("\"8000\""), std::string::npos) << out;
}

TEST(JsonTest, NestedRepeatedAndOptionalFields) {
  proto::JobSpec spec;
  spec.set_seed(std::numeric_limits<std::uint64_t>::max());
  spec.mutable_engine()->add_instances("herding-c1");
  spec.mutable_engine()->add_instances("a \"b\"\n");
  spec.mutable_simulation()->set_sheep(3);
  const std::string out = FromMessage(spec);
  EXPECT_NE(out.find("\"seed\":18446744073709551615"), std::string::npos) << out;  // exact
  EXPECT_NE(out.find("\"instances\":[\"herding-c1\",\"a \\\"b\\\"\\n\"]"), std::string::npos) << out;
  EXPECT_NE(out.find("\"simulation\":{\"sheep\":3}"), std::string::npos) << out;  // unset optionals out
}

TEST(JsonTest, NumbersAndStrings) {
  EXPECT_EQ(Number(0.1), "0.1");
  EXPECT_EQ(Number(1.0), "1");
  EXPECT_EQ(Number(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(Number(std::nan("")), "null");
  EXPECT_EQ(Number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(Number(std::int64_t{-9007199254740993}), "-9007199254740993");
  EXPECT_EQ(String("tab\there \x01 \\ é"), "\"tab\\there \\u0001 \\\\ é\"");
}

}  // namespace
}  // namespace shepherd::json
