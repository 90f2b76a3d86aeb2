// The evaluations CSV of a job (docs/service.md): a header line, then one line per finished
// evaluation in evaluation order. The master writes it from its store (JobStore::
// WriteEvaluationsCsv) and a client from the master's GetJobEvaluations pages
// (`shepherd result --evaluations`); both write through here, so the two files are the same
// bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace shepherd {

// One evaluation as a line of the CSV. The views must outlive the call that formats the row.
struct EvaluationsCsvRow {
  std::uint64_t job_id = 0;
  std::uint64_t evaluation_id = 0;
  std::uint64_t candidate = 0;
  int instance_index = 0;
  std::string_view instance;
  std::uint64_t seed = 0;
  double cost = 0.0;
  double score = 0.0;
  std::string_view worker;
  double wall_seconds = 0.0;
};

// "job,evaluation,candidate,instance_index,instance,seed,cost,score,worker,wall_seconds\n".
std::string_view EvaluationsCsvHeader();

// Appends the row's line to `out`: integers in decimal, cost and score exact (%.17g, they
// read back to the same double), wall seconds to the microsecond, strings as they are (the
// master's instance and worker names contain no comma).
void AppendEvaluationsCsvRow(const EvaluationsCsvRow& row, std::string& out);

}  // namespace shepherd
