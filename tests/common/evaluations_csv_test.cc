// The evaluations CSV's exact bytes: the master's file and a client's copy come from here.
#include "shepherd/common/evaluations_csv.h"

#include <string>

#include "gtest/gtest.h"

namespace shepherd {
namespace {

TEST(EvaluationsCsvTest, HeaderAndRowsAreTheMastersFormat) {
  std::string csv(EvaluationsCsvHeader());
  AppendEvaluationsCsvRow({3, 17, 4, 2, "herding-c2", 18446744073709551615ull, 0.1, -1.0 / 3.0,
                           "node7:12:5", 0.25},
                          csv);
  AppendEvaluationsCsvRow({3, 18, 4, 0, "aggregation-c3", 0, 2.0, 1e-300, "", 1.0000005},
                          csv);
  EXPECT_EQ(csv,
            "job,evaluation,candidate,instance_index,instance,seed,cost,score,worker,"
            "wall_seconds\n"
            "3,17,4,2,herding-c2,18446744073709551615,0.10000000000000001,"
            "-0.33333333333333331,node7:12:5,0.250000\n"
            "3,18,4,0,aggregation-c3,0,2,1e-300,,1.000001\n");
}

}  // namespace
}  // namespace shepherd
