// The evaluations CSV of a job (docs/service.md): a header line, then one line per finished
// evaluation in evaluation order. The master writes it from its store (JobStore::
// WriteEvaluationsCsv) and a client from the master's GetJobEvaluations pages
// (`shepherd result --evaluations`); both write through here, so the two files are the same
// bytes.
#pragma once

#include <string>
#include <string_view>

#include "shepherd/common/evaluation_record.h"

namespace shepherd {

// "job,evaluation,candidate,instance_index,instance,seed,cost,score,worker,wall_seconds\n".
std::string_view EvaluationsCsvHeader();

// Appends the row's line to `out`: integers in decimal, cost and score exact (%.17g, they
// read back to the same double), wall seconds to the microsecond, strings as they are (the
// master's instance and worker names contain no comma). The controller and finish time are
// not in the CSV.
void AppendEvaluationsCsvRow(const EvaluationRecord& row, std::string& out);

}  // namespace shepherd
