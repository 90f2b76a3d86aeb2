#include "shepherd/common/evaluations_csv.h"

#include "absl/strings/str_format.h"

namespace shepherd {

std::string_view EvaluationsCsvHeader() {
  return "job,evaluation,candidate,instance_index,instance,seed,cost,score,worker,"
         "wall_seconds\n";
}

void AppendEvaluationsCsvRow(const EvaluationRecord& r, std::string& out) {
  absl::StrAppendFormat(&out, "%d,%d,%d,%d,%s,%d,%.17g,%.17g,%s,%.6f\n", r.job_id,
                        r.evaluation_id, r.candidate, r.instance_index, r.instance, r.seed,
                        r.cost, r.score, r.worker, r.wall_seconds);
}

}  // namespace shepherd
