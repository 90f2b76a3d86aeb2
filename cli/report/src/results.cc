#include "shepherd/report/results.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "shepherd/common/exact_double.h"

namespace shepherd::experiment {
namespace {

bool ParseU64(const std::string& s, std::uint64_t& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  out = std::strtoull(s.c_str(), nullptr, 10);
  return errno == 0;
}

bool ParseI64(const std::string& s, std::int64_t& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}

bool ParseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

// Reads `path` as CSV with the classic or the sweep header (the one found goes to `*layout`,
// nullopt if the file is missing); calls row(fields, where, layout) for each data line.
template <typename Fn>
absl::Status ReadTable(const std::string& path, std::string_view classic, std::string_view sweep,
                       bool required, std::optional<TableLayout>* layout, Fn row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (required) return absl::NotFoundError(absl::StrCat("cannot read ", path));
    return absl::OkStatus();
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  size_t pos = 0;
  int line_number = 0;
  std::string_view header = classic;
  TableLayout found = TableLayout::kClassic;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // an interrupted last line
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = absl::StrCat(path, ":", line_number);
    if (line_number == 1) {
      if (line == sweep && sweep != classic) {
        header = sweep;
        found = TableLayout::kSweep;
      } else if (line != classic) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": header is '", line, "', expected '", std::string(classic), "'",
                         sweep != classic ? absl::StrCat(" or '", std::string(sweep), "'") : ""));
      }
      *layout = found;
      continue;
    }
    const size_t columns = std::count(header.begin(), header.end(), ',') + 1;
    if (line.empty()) continue;
    auto fields = SplitCsvLine(line);
    if (!fields.ok()) return absl::InvalidArgumentError(absl::StrCat(where, ": ", fields.status().message()));
    if (fields->size() != columns) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": ", fields->size(), " fields, expected ", columns));
    }
    absl::Status s = row(*fields, where, found);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::Status BadField(const std::string& where, std::string_view name, const std::string& value) {
  return absl::InvalidArgumentError(absl::StrCat(where, ": ", std::string(name), " '", value, "' is not valid"));
}

}  // namespace

std::string CsvField(std::string_view field) {
  if (field.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(field);
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

absl::StatusOr<std::vector<std::string>> SplitCsvLine(std::string_view line) {
  std::vector<std::string> fields;
  std::string current;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          current += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        current += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (quoted) return absl::InvalidArgumentError("unterminated quoted field");
  fields.push_back(std::move(current));
  return fields;
}

std::string_view EvaluationsHeader(TableLayout layout) {
  return layout == TableLayout::kSweep ? kEvaluationsSweepHeader : kEvaluationsHeader;
}

std::string_view AssessmentHeader(TableLayout layout) {
  return layout == TableLayout::kSweep ? kAssessmentSweepHeader : kAssessmentHeader;
}

std::string FormatRow(const EvaluationRow& r, TableLayout layout) {
  const std::string budget = layout == TableLayout::kSweep ? absl::StrCat(r.budget, ",") : "";
  return absl::StrCat(r.method, ",", r.scenario, ",", budget, r.run, ",", r.task, ",", r.candidate, ",",
                      r.instance, ",", r.seed, ",", Exact17g(r.cost), ",", Exact17g(r.score));
}

std::string FormatRow(const DesignRow& r) {
  return absl::StrCat(r.method, ",", r.scenario, ",", r.run, ",", r.seed, ",", r.engine_seed, ",",
                      r.budget, ",", r.evaluations, ",", Exact17g(r.estimated_cost), ",",
                      CsvField(r.design_file), ",", CsvField(r.design));
}

std::string FormatRow(const AssessmentRow& r, TableLayout layout) {
  if (layout == TableLayout::kSweep) {
    return absl::StrCat(r.method, ",", r.scenario, ",", r.budget, ",", r.run, ",", r.assessment,
                        ",", r.seed, ",", Exact17g(r.score), ",", Exact17g(r.cost));
  }
  return absl::StrCat(r.method, ",", r.scenario, ",", r.run, ",", r.seed, ",",
                      Exact17g(r.score), ",", Exact17g(r.cost));
}

absl::StatusOr<ResultsTables> ReadResults(const std::string& dir, bool require_all) {
  ResultsTables t;
  std::optional<TableLayout> evaluations_layout, assessments_layout, designs_layout;
  absl::Status s = ReadTable(
      dir + "/evaluations.csv", kEvaluationsHeader, kEvaluationsSweepHeader, require_all,
      &evaluations_layout,
      [&](const std::vector<std::string>& all, const std::string& where,
          TableLayout layout) -> absl::Status {
        EvaluationRow r;
        std::vector<std::string> f = all;
        if (layout == TableLayout::kSweep) {
          if (!ParseI64(f[2], r.budget) || r.budget < 1) return BadField(where, "budget", f[2]);
          f.erase(f.begin() + 2);
        }
        r.method = f[0];
        r.scenario = f[1];
        std::int64_t run = 0, instance = 0;
        if (!ParseI64(f[2], run)) return BadField(where, "run", f[2]);
        if (!ParseU64(f[3], r.task)) return BadField(where, "task", f[3]);
        if (!ParseU64(f[4], r.candidate)) return BadField(where, "candidate", f[4]);
        if (!ParseI64(f[5], instance)) return BadField(where, "instance", f[5]);
        if (!ParseU64(f[6], r.seed)) return BadField(where, "seed", f[6]);
        if (!ParseDouble(f[7], r.cost)) return BadField(where, "cost", f[7]);
        if (!ParseDouble(f[8], r.score)) return BadField(where, "score", f[8]);
        r.run = static_cast<int>(run);
        r.instance = static_cast<int>(instance);
        t.evaluations.push_back(std::move(r));
        return absl::OkStatus();
      });
  if (!s.ok()) return s;
  s = ReadTable(dir + "/designs.csv", kDesignsHeader, kDesignsHeader, require_all, &designs_layout,
                [&](const std::vector<std::string>& f, const std::string& where,
                    TableLayout) -> absl::Status {
                  DesignRow r;
                  r.method = f[0];
                  r.scenario = f[1];
                  std::int64_t run = 0;
                  if (!ParseI64(f[2], run)) return BadField(where, "run", f[2]);
                  if (!ParseU64(f[3], r.seed)) return BadField(where, "seed", f[3]);
                  if (!ParseU64(f[4], r.engine_seed)) return BadField(where, "engine_seed", f[4]);
                  if (!ParseI64(f[5], r.budget)) return BadField(where, "budget", f[5]);
                  if (!ParseI64(f[6], r.evaluations)) return BadField(where, "evaluations", f[6]);
                  if (!ParseDouble(f[7], r.estimated_cost)) return BadField(where, "estimated_cost", f[7]);
                  r.run = static_cast<int>(run);
                  r.design_file = f[8];
                  r.design = f[9];
                  t.designs.push_back(std::move(r));
                  return absl::OkStatus();
                });
  if (!s.ok()) return s;
  s = ReadTable(dir + "/assessment.csv", kAssessmentHeader, kAssessmentSweepHeader, require_all,
                &assessments_layout,
                [&](const std::vector<std::string>& all, const std::string& where,
                    TableLayout layout) -> absl::Status {
                  AssessmentRow r;
                  std::vector<std::string> f = all;
                  if (layout == TableLayout::kSweep) {
                    std::int64_t index = 0;
                    if (!ParseI64(f[2], r.budget) || r.budget < 0) return BadField(where, "budget", f[2]);
                    if (!ParseI64(f[4], index) || index < 1 || index > 1000) {
                      return BadField(where, "assessment", f[4]);
                    }
                    r.assessment = static_cast<int>(index);
                    f.erase(f.begin() + 4);
                    f.erase(f.begin() + 2);
                  }
                  r.method = f[0];
                  r.scenario = f[1];
                  std::int64_t run = 0;
                  if (!ParseI64(f[2], run)) return BadField(where, "run", f[2]);
                  if (!ParseU64(f[3], r.seed)) return BadField(where, "seed", f[3]);
                  if (!ParseDouble(f[4], r.score)) return BadField(where, "score", f[4]);
                  if (!ParseDouble(f[5], r.cost)) return BadField(where, "cost", f[5]);
                  r.run = static_cast<int>(run);
                  t.assessments.push_back(std::move(r));
                  return absl::OkStatus();
                });
  if (!s.ok()) return s;
  if (evaluations_layout && assessments_layout && *evaluations_layout != *assessments_layout) {
    return absl::InvalidArgumentError(absl::StrCat(
        dir, ": evaluations.csv and assessment.csv have different layouts (one has the sweep's "
             "budget column, the other not)"));
  }
  if (evaluations_layout == TableLayout::kSweep || assessments_layout == TableLayout::kSweep) {
    t.layout = TableLayout::kSweep;
  }
  return t;
}

}  // namespace shepherd::experiment
