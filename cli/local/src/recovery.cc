#include "shepherd/local/recovery.h"

#include <charconv>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"

namespace shepherd::local {
namespace {

// The fields of one CSV row (RFC 4180 quotes; rows never span lines in a tune log).
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

bool ReadUnsigned(const std::string& text, std::uint64_t* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool ReadReal(const std::string& text, double* out) {
  if (text == "NA") {
    *out = -1.0;
    return true;
  }
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

}  // namespace

absl::StatusOr<Recovery> ReadRecoveryFile(const std::string& path) {
  // A long tune's log is large (about 60 MB for the paper's 100 000 runs of Pistacchio's
  // space): the bound is a log's, 256 MiB, not an input file's 1 MiB.
  auto text = ReadBoundedFile(path, "recoveryFile", std::size_t{1} << 28);
  if (!text.ok()) return text.status();
  Recovery r;
  r.path = path;
  std::size_t begin = 0;
  int number = 0;
  std::map<std::string, int> column;
  auto fail = [&](const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat("recoveryFile: ", path, ":", number, ": ", why));
  };
  bool have_run = false;
  while (begin < text->size()) {
    const std::size_t end = text->find('\n', begin);
    if (end == std::string::npos) break;  // cut short by a kill: not a row
    const std::string line = text->substr(begin, end - begin);
    begin = end + 1;
    ++number;
    const std::vector<std::string> f = CsvFields(line);
    if (number == 1) {
      for (std::size_t i = 0; i < f.size(); ++i) column.emplace(f[i], static_cast<int>(i));
      for (const char* name : {"event", "task", "configuration", "instance_id", "instance", "seed", "cost", "time"}) {
        if (!column.count(name)) return fail(absl::StrCat("not a shepherd tune log (no column '", name, "')"));
      }
      continue;
    }
    if (f.size() < column.size()) return fail("fewer fields than the header names");
    auto at = [&](const char* name) -> const std::string& { return f[column.at(name)]; };
    const std::string& event = at("event");
    if (event == "run") {
      if (!ReadUnsigned(at("seed"), &r.seed)) return fail("the run's seed is not a number");
      have_run = true;
      continue;
    }
    if (event != "experiment" && event != "test") continue;
    RecordedExperiment e;
    std::uint64_t task = 0;
    if (!ReadUnsigned(at("configuration"), &e.configuration) || !ReadUnsigned(at("seed"), &e.seed) ||
        !ReadReal(at("cost"), &e.cost) || !ReadReal(at("time"), &e.time) ||
        (event == "experiment" && !ReadUnsigned(at("task"), &task))) {
      return fail("an experiment's configuration, task, seed, cost or time is not a number");
    }
    e.instance_id = at("instance_id");
    e.instance = at("instance");
    if (event == "experiment") {
      r.race[task] = e;
    } else {
      r.test[{e.configuration, e.instance_id}] = e;
    }
  }
  if (!have_run) return fail("no run row (the log's second line)");
  return r;
}

TaskEvaluator ResumingEvaluator(const Recovery& recovery, TaskEvaluator evaluator) {
  return [&recovery, evaluator = std::move(evaluator)](
             const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    auto it = recovery.race.find(task.id);
    if (it == recovery.race.end()) return evaluator(task);
    const RecordedExperiment& e = it->second;
    if (e.configuration != task.candidate || e.seed != task.seed ||
        e.instance_id != std::to_string(task.instance_position + 1) || e.instance != task.instance) {
      return absl::FailedPreconditionError(absl::StrCat(
          "recoveryFile: ", recovery.path, ": experiment ", task.id, " was configuration ",
          e.configuration, " on instance ", e.instance_id, " (", e.instance, ") with seed ", e.seed,
          ", this run's is ", task.candidate, " on ", task.instance_position + 1, " (", task.instance,
          ") with seed ", task.seed,
          ": not the run of this scenario"));
    }
    engine::EvaluationResult r;
    r.task_id = task.id;
    r.cost = e.cost;
    r.score = -e.cost;
    r.time = e.time;
    return r;
  };
}

}  // namespace shepherd::local
