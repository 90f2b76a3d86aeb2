#include "shepherd/local/race_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>

#include "absl/strings/str_cat.h"
#include "shepherd/common/exact_double.h"

namespace shepherd::local {
namespace {

constexpr const char* kColumns[] = {"event", "iteration", "step", "task", "configuration",
                                    "instance_id", "instance", "seed", "cost", "time", "rank",
                                    "instances"};

// A text field in double quotes, '"' doubled (RFC 4180, what read.csv reads).
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

std::string Number(double x) {
  if (!std::isfinite(x)) return "NA";
  std::string out;
  AppendExactDouble(x, &out);
  return out;
}

std::string Optional(std::uint64_t x) { return x == 0 ? "NA" : std::to_string(x); }

}  // namespace

RaceLog::RaceLog(int fd, std::string path, const ParameterSpace& space)
    : fd_(fd), path_(std::move(path)), space_(space) {
  for (std::size_t i = 0; i < space_.file_order().size(); ++i) na_values_ += ",NA";
}

RaceLog::~RaceLog() {
  if (fd_ >= 0) ::close(fd_);
}

absl::StatusOr<std::unique_ptr<RaceLog>> RaceLog::Open(const std::string& path,
                                                       const ParameterSpace& space) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("logFile: cannot write '", path, "': ", std::strerror(errno)));
  }
  std::unique_ptr<RaceLog> log(new RaceLog(fd, path, space));
  std::set<std::string> fixed(std::begin(kColumns), std::end(kColumns));
  std::string header;
  for (const char* c : kColumns) absl::StrAppend(&header, header.empty() ? "" : ",", c);
  for (int i : space.file_order()) {
    const std::string& name = space.parameters()[i].name;
    absl::StrAppend(&header, ",", fixed.count(name) ? "parameter." : "", name);
  }
  log->Write(header + "\n");
  if (!log->status().ok()) return log->status();
  return log;
}

const std::string& RaceLog::Values(std::uint64_t configuration, const std::string& switches) {
  auto it = values_.find(configuration);
  if (it != values_.end()) return it->second;
  std::string row;
  auto config = space_.FromCommandLine(switches);
  if (!config.ok()) {
    row = na_values_;
  } else {
    for (int i : space_.file_order()) {
      const Parameter& p = space_.parameters()[i];
      const bool text = p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal;
      const std::string value = space_.ValueText(i, *config);
      row += ",";
      row += value == "NA" || !text ? value : Quoted(value);
    }
  }
  return values_.emplace(configuration, std::move(row)).first->second;
}

void RaceLog::Run(std::uint64_t seed, int instances) {
  Write(absl::StrCat("run,NA,NA,NA,NA,NA,NA,", seed, ",NA,NA,NA,", instances, na_values_, "\n"));
}

void RaceLog::Experiment(const LogExperiment& e) {
  const bool test = e.iteration == 0;
  Write(absl::StrCat(test ? "test," : "experiment,", test ? "NA" : std::to_string(e.iteration), ",",
                     test ? "NA" : std::to_string(e.step), ",", Optional(e.task), ",",
                     e.configuration, ",", Quoted(e.instance_id), ",", Quoted(e.instance), ",",
                     e.seed, ",", Number(e.cost), ",", e.time < 0 ? "NA" : Number(e.time),
                     ",NA,NA", Values(e.configuration, e.switches), "\n"));
}

void RaceLog::Eliminated(int iteration, int step, std::uint64_t configuration) {
  Write(absl::StrCat("eliminated,", iteration, ",", step, ",NA,", configuration,
                     ",NA,NA,NA,NA,NA,NA,NA", na_values_, "\n"));
}

void RaceLog::Elite(int iteration, int rank, std::uint64_t configuration, double mean_cost,
                    int instances, const std::string& switches) {
  const bool test = iteration == 0;
  Write(absl::StrCat(test ? "test_elite,NA" : "elite,", test ? "" : std::to_string(iteration),
                     ",NA,NA,", configuration, ",NA,NA,NA,", Number(mean_cost), ",NA,", rank, ",",
                     instances, Values(configuration, switches), "\n"));
}

void RaceLog::Write(const std::string& row) {
  if (!status_.ok()) return;
  std::size_t done = 0;
  while (done < row.size()) {
    const ssize_t n = ::write(fd_, row.data() + done, row.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      status_ = absl::DataLossError(
          absl::StrCat("logFile: cannot write '", path_, "': ", std::strerror(errno)));
      return;
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace shepherd::local
