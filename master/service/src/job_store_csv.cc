// JobStore::WriteEvaluationsCsv: a job's journal as the evaluations CSV (common/evaluations_csv.h).
#include <cstdio>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "shepherd/common/evaluations_csv.h"
#include "shepherd/service/job_store.h"

namespace shepherd::service {

absl::Status JobStore::WriteEvaluationsCsv(std::uint64_t job_id, const std::string& path) {
  auto records = LoadEvaluations(job_id);
  if (!records.ok()) return records.status();
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", tmp));
    out << EvaluationsCsvHeader();
    std::string line;
    for (const EvaluationRecord& r : *records) {
      line.clear();
      AppendEvaluationsCsvRow(r, line);
      out << line;
    }
    if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", tmp));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return absl::UnavailableError(absl::StrCat("cannot rename ", tmp, " to ", path));
  }
  return absl::OkStatus();
}

}  // namespace shepherd::service
