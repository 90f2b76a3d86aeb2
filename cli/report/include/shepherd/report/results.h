// The results folder of an experiment (docs/experiments.md): tidy CSV tables, written as the
// experiment goes and read back by `shepherd report` (which needs nothing else).
//
//   evaluations.csv  method,scenario,run,task,candidate,instance,seed,cost,score
//   designs.csv      method,scenario,run,seed,engine_seed,budget,evaluations,estimated_cost,
//                    design_file,design
//   assessment.csv   method,scenario,run,seed,score,cost
//   designs/<method>-<scenario>-<run>.fsm | .genome   (the design, usable by AutoMoDe)
//
// A budget sweep's folder (or one with several assessments a design) has the sweep layout:
// evaluations.csv gains `budget` after scenario, assessment.csv `budget` and `assessment`
// (1-based index among the design's assessments); designs.csv is the same in both (it always
// had `budget`). The header says which layout a table has; the reader takes both.
//
// Numbers are printed with 17 significant digits (doubles round-trip exactly).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd::experiment {

// Which columns the tables have (see above).
enum class TableLayout { kClassic, kSweep };

struct EvaluationRow {
  std::string method, scenario;
  int run = 0;
  std::uint64_t task = 0, candidate = 0;
  int instance = 0;
  std::uint64_t seed = 0;
  double cost = 0.0, score = 0.0;
  std::int64_t budget = 0;  // the design run's budget (sweep layout; 0 in a classic table)
};

struct DesignRow {
  std::string method, scenario;
  int run = 0;
  std::uint64_t seed = 0;         // the design run's seed (0: manual, rwalk)
  std::uint64_t engine_seed = 0;  // its engine's generator seed (0: manual, rwalk)
  std::int64_t budget = 0;        // simulations allowed (0: manual, rwalk)
  std::int64_t evaluations = 0;   // simulations used
  double estimated_cost = 0.0;    // the engine's estimate of the design's cost (NaN: none)
  std::string design_file;        // relative to the folder: designs/<key>.fsm|.genome
  std::string design;             // FSM string; for EvoCMY the genome file path (= design_file)
};

struct AssessmentRow {
  std::string method, scenario;
  int run = 0;
  std::uint64_t seed = 0;
  double score = 0.0, cost = 0.0;
  std::int64_t budget = 0;  // of the design assessed (sweep layout; 0 for manual, rwalk, classic)
  int assessment = 1;       // 1..assessments_per_design (sweep layout; 1 in a classic table)
};

inline constexpr std::string_view kEvaluationsHeader =
    "method,scenario,run,task,candidate,instance,seed,cost,score";
inline constexpr std::string_view kDesignsHeader =
    "method,scenario,run,seed,engine_seed,budget,evaluations,estimated_cost,design_file,design";
inline constexpr std::string_view kAssessmentHeader = "method,scenario,run,seed,score,cost";
inline constexpr std::string_view kEvaluationsSweepHeader =
    "method,scenario,budget,run,task,candidate,instance,seed,cost,score";
inline constexpr std::string_view kAssessmentSweepHeader =
    "method,scenario,budget,run,assessment,seed,score,cost";
std::string_view EvaluationsHeader(TableLayout layout);
std::string_view AssessmentHeader(TableLayout layout);

// One CSV line each (no newline).
std::string FormatRow(const EvaluationRow& r, TableLayout layout = TableLayout::kClassic);
std::string FormatRow(const DesignRow& r);
std::string FormatRow(const AssessmentRow& r, TableLayout layout = TableLayout::kClassic);

struct ResultsTables {
  // kSweep when evaluations.csv or assessment.csv has the sweep header (they must agree).
  TableLayout layout = TableLayout::kClassic;
  std::vector<EvaluationRow> evaluations;
  std::vector<DesignRow> designs;
  std::vector<AssessmentRow> assessments;
};

// Reads the three tables of `dir`. A missing file is an empty table (except when
// `require_all`); a last line without its newline (an interrupted write) is ignored.
// Errors: InvalidArgument "FILE:LINE: ..." naming the bad field or header (either layout's
// header is accepted; two tables of different layouts are refused).
absl::StatusOr<ResultsTables> ReadResults(const std::string& dir, bool require_all = false);

// CSV fields: quoted when they hold a comma, a quote or a line break.
std::string CsvField(std::string_view field);
// Splits one CSV line into fields. Error: an unterminated quote.
absl::StatusOr<std::vector<std::string>> SplitCsvLine(std::string_view line);
// Doubles in these files: shepherd::Exact17g (common/exact_double.h).

}  // namespace shepherd::experiment
