#include "service_cli.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "cli_util.h"
#include "shepherd/json/json.h"
#include "shepherd/client/status_watch.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::cli {

void AddServiceOptions(CLI::App* command, ServiceOptions* options) {
  command->add_option("--master", options->master, "the master's address")
      ->capture_default_str();
  command->add_flag("--json", options->json, "print JSON instead of text");
  command->add_option("--timeout-ms", options->timeout_ms,
                      "how long to wait for the master's reply")
      ->capture_default_str()
      ->check(command_line::PositiveInteger());
  AddCurveOptions(command, &options->curve_master_key, &options->curve_key);
}

CLI::App* AddClientCommand(CLI::App& app, const std::string& name, const std::string& description,
                           JobArgument job, const std::string& job_help,
                           std::function<void(const ClientCall&)> action) {
  CLI::App* cmd = app.add_subcommand(name, description);
  auto options = std::make_shared<ServiceOptions>();
  auto job_id = std::make_shared<std::uint64_t>(0);
  if (job != JobArgument::kNone) {
    CLI::Option* argument = AddJobArgument(cmd, job_id.get(), job_help);
    if (job == JobArgument::kRequired) argument->required();
  }
  AddServiceOptions(cmd, options.get());
  cmd->callback([options, job_id, action = std::move(action)] {
    client::Client client(options->master, options->timeout_ms, CurveKeysOrExit(*options));
    action(ClientCall{client, *options, *job_id});
  });
  return cmd;
}

proto::JobSpec LoadJobOrExit(const std::string& path) {
  auto spec = shepherd::LoadJobSpecFile(path);
  if (!spec.ok()) ExitWithError(spec.status());
  if (absl::Status budget = engine::CheckJobBudget(*spec); !budget.ok()) {
    ExitWithError(absl::StrCat(path, ": ", budget.message()));
  }
  return *std::move(spec);
}

void AddCurveOptions(CLI::App* command, std::string* curve_master_key, std::string* curve_key) {
  command->add_option("--curve-master-key", *curve_master_key,
                      "the master's public key file (its .pub): connect with CURVE "
                      "(docs/security.md)")
      ->envname("SHEPHERD_CURVE_MASTER_KEY");
  command->add_option("--curve-key", *curve_key,
                      "this client's key pair file (NAME.key of shepherd keygen; NAME.pub must be "
                      "in the master's allowed folder)")
      ->envname("SHEPHERD_CURVE_KEY");
}

shepherd::CurveClientKeys CurveKeysOrExit(const std::string& curve_master_key,
                                         const std::string& curve_key) {
  return ValueOrExit(shepherd::LoadCurveClientKeys(curve_master_key, curve_key));
}

shepherd::CurveClientKeys CurveKeysOrExit(const ServiceOptions& options) {
  return CurveKeysOrExit(options.curve_master_key, options.curve_key);
}

std::string ToJson(const google::protobuf::Message& message) {
  return json::FromMessage(message);
}

std::string JobStateName(proto::JobState state) {
  switch (state) {
    case proto::JOB_QUEUED: return "queued";
    case proto::JOB_RUNNING: return "running";
    case proto::JOB_DONE: return "done";
    case proto::JOB_FAILED: return "failed";
    case proto::JOB_CANCELLED: return "cancelled";
    default: return "unknown";
  }
}

std::string MethodName(proto::Method method) {
  switch (method) {
    case proto::METHOD_PISTACCHIO: return "pistacchio";
    case proto::METHOD_EVOCMY: return "evocmy";
    case proto::METHOD_IRACE: return "irace";
    default: return "-";
  }
}

std::string ProgressLine(const proto::JobStatus& s, int width) {
  const double budget = s.budget() > 0 ? static_cast<double>(s.budget()) : 1.0;
  const double fraction = std::min(1.0, static_cast<double>(s.results()) / budget);
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::string bar = std::string(filled, '#') + std::string(width - filled, '.');
  std::string best = s.has_best() ? absl::StrFormat("%.4g", s.best().estimated_cost()) : "-";
  return absl::StrFormat("job %d [%s] %3.0f%% %d/%d evaluations | best cost %s | %.0f ev/s | "
                         "%d workers | %s",
                         s.job_id(), bar, 100.0 * fraction, s.results(), s.budget(), best,
                         s.evaluations_per_second(), s.workers(), JobStateName(s.state()));
}

namespace {

bool Finished(proto::JobState s) {
  return s == proto::JOB_DONE || s == proto::JOB_FAILED || s == proto::JOB_CANCELLED;
}

proto::JobStatus QueryStatus(client::Client& client, std::uint64_t job_id) {
  return ValueOrExit(client.Status(job_id));
}

}  // namespace

proto::JobStatus WatchJob(client::Client& client, std::uint64_t job_id, bool json) {
  std::unique_ptr<client::StatusWatch> watch =
      ValueOrExit(client::StatusWatch::Open(client, job_id));
  const bool tty = isatty(STDERR_FILENO);
  std::map<std::uint64_t, proto::JobStatus> last;
  auto draw = [&](const proto::JobStatus& s, bool final_line) {
    if (json) {
      std::cout << ToJson(s) << std::endl;
      return;
    }
    if (tty) {
      std::fprintf(stderr, "\r\033[K%s%s", ProgressLine(s).c_str(), final_line ? "\n" : "");
    } else {
      std::fprintf(stderr, "%s\n", ProgressLine(s).c_str());
    }
    std::fflush(stderr);
  };
  proto::JobStatus current;
  if (job_id) {
    current = QueryStatus(client, job_id);  // also: the job exists
    draw(current, Finished(current.state()));
    if (Finished(current.state())) return current;
  }
  auto last_event = std::chrono::steady_clock::now();
  auto last_draw = std::chrono::steady_clock::now() - std::chrono::hours(1);
  for (;;) {
    const std::optional<proto::JobStatus> event =
        ValueOrExit(watch->Next(std::chrono::milliseconds(500)));
    const auto now = std::chrono::steady_clock::now();
    if (event) {
      last_event = now;
      const proto::JobStatus& s = *event;
      const bool done = Finished(s.state());
      // Redraw at most 10 times a second on a terminal, once a second otherwise.
      const auto gap = tty || json ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
      if (done || now - last_draw >= gap) {
        draw(s, done);
        last_draw = now;
      }
      if (job_id && done) return QueryStatus(client, job_id);
      continue;
    }
    if (now - last_event > std::chrono::seconds(3)) {
      // Quiet: ask directly (a finished job, or a master that went away).
      last_event = now;
      if (job_id) {
        current = QueryStatus(client, job_id);
        draw(current, Finished(current.state()));
        if (Finished(current.state())) return current;
      } else {
        (void)ValueOrExit(client.JobsPage(0, 1));  // only: is the master still there?
      }
    }
  }
}

void PrintResult(const proto::JobResult& r, bool json) {
  if (json) {
    std::cout << ToJson(r) << std::endl;
    return;
  }
  const proto::JobStatus& s = r.status();
  std::cout << "job " << s.job_id() << " (" << JobStateName(s.state()) << ", " << s.results()
            << "/" << s.budget() << " evaluations)\n";
  if (!s.error().empty()) std::cout << "error: " << s.error() << "\n";
  if (r.has_best()) {
    std::cout << "best design: " << r.best().controller() << "\n"
              << "cost: " << Exact17g(r.best().estimated_cost()) << " (mean of "
              << r.best().evaluations() << " evaluations)\n";
  } else {
    std::cout << "best design: none yet\n";
  }
  std::cout << "evaluations: " << r.evaluations_csv() << "\n";
}

}  // namespace shepherd::cli
