// The evaluations CSV's exact bytes: the master's file and a client's copy come from here.
#include "shepherd/common/evaluations_csv.h"

#include <string>

#include "gtest/gtest.h"

namespace shepherd {
namespace {

TEST(EvaluationsCsvTest, HeaderAndRowsAreTheMastersFormat) {
  std::string csv(EvaluationsCsvHeader());
  AppendEvaluationsCsvRow({.job_id = 3, .evaluation_id = 17, .candidate = 4, .instance_index = 2,
                           .instance = "herding-c2", .seed = 18446744073709551615ull,
                           .controller = "--nstates 1", .cost = 0.1, .score = -1.0 / 3.0,
                           .worker = "node7:12:5", .wall_seconds = 0.25, .finished_unix_ms = 9},
                          csv);
  AppendEvaluationsCsvRow({.job_id = 3, .evaluation_id = 18, .candidate = 4, .instance_index = 0,
                           .instance = "aggregation-c3", .seed = 0, .controller = "", .cost = 2.0,
                           .score = 1e-300,
                           .worker = "", .wall_seconds = 1.0000005, .finished_unix_ms = 0},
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
