// One finished evaluation: what the master journals (JobStore), pages to clients and writes
// as a line of the evaluations CSV (evaluations_csv.h). The one record type of an evaluation
// row on every side.
#pragma once

#include <cstdint>
#include <string>

namespace shepherd {

struct EvaluationRecord {
  std::uint64_t job_id = 0;
  std::uint64_t evaluation_id = 0;
  std::uint64_t candidate = 0;
  int instance_index = 0;
  std::string instance;
  std::uint64_t seed = 0;
  std::string controller;  // stored once per (job, candidate); empty: stored already
  double cost = 0.0;
  double score = 0.0;
  std::string worker;
  double wall_seconds = 0.0;
  std::int64_t finished_unix_ms = 0;
};

}  // namespace shepherd
