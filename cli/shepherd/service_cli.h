// What the service's subcommands (submit, jobs, status, watch, result, cancel, workers, run)
// share: the --master/--json/--timeout/--curve-* options, the client commands' skeleton, JSON
// output and the progress bar.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "CLI/CLI.hpp"
#include "google/protobuf/message.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/client/client.h"

namespace shepherd::cli {

struct ServiceOptions {
  std::string master = "tcp://127.0.0.1:5555";
  bool json = false;
  int timeout_ms = 3000;
  std::string curve_master_key;  // the master's .pub: connect with CURVE (docs/security.md)
  std::string curve_key;         // this client's key pair (NAME.key)
};

// Adds --master, --json, --timeout-ms, --curve-master-key and --curve-key to `command`.
void AddServiceOptions(CLI::App* command, ServiceOptions* options);
// What a client command's action is given: a client of the master the options name (with
// their CURVE keys), the options (--json), and the JOB argument (0: none given, or the command
// takes none).
struct ClientCall {
  client::Client& client;
  const ServiceOptions& options;
  std::uint64_t job = 0;
};
enum class JobArgument { kNone, kRequired, kOptional };

// The skeleton of the client commands (cancel, status, result, watch, jobs, workers): the
// subcommand `name` with a JOB argument (`job`, described by `job_help`), the service options,
// and a callback that connects a client (a bad key file: one line, exit 1) and runs `action`.
// Returns the subcommand, for the command's own options (the action reads them through what
// it captured).
CLI::App* AddClientCommand(CLI::App& app, const std::string& name, const std::string& description,
                           JobArgument job, const std::string& job_help,
                           std::function<void(const ClientCall&)> action);

// Adds only --curve-master-key and --curve-key (SHEPHERD_CURVE_MASTER_KEY / SHEPHERD_CURVE_KEY
// in the environment when not given).
void AddCurveOptions(CLI::App* command, std::string* curve_master_key, std::string* curve_key);

// The CURVE keys of the options (none when neither flag is given); a bad key file prints one
// line and exits non-zero.
shepherd::CurveClientKeys CurveKeysOrExit(const std::string& curve_master_key,
                                         const std::string& curve_key);
shepherd::CurveClientKeys CurveKeysOrExit(const ServiceOptions& options);

// The job file at `path` (LoadJobSpecFile: the job's rules) with a budget the engines accept
// (engine::CheckJobBudget), for `submit` and `run`; otherwise one line naming the file and the
// field, exit 1.
proto::JobSpec LoadJobOrExit(const std::string& path);

// The message as one line of JSON (proto field names, defaults included).
std::string ToJson(const google::protobuf::Message& message);

std::string JobStateName(proto::JobState state);  // "running", "done", ...
std::string MethodName(proto::Method method);     // "pistacchio", "evocmy", ...

// "[#######.......]  45%  450/1000 evaluations | best 3.000 | 210 ev/s | 2 workers"
std::string ProgressLine(const proto::JobStatus& status, int width = 30);

// Follows job `job_id` (0: every job) on the master's status socket (with the client's CURVE
// keys), drawing the progress bar on stderr (or printing each event as JSON on stdout with
// `json`), until the job ends (never, with job_id 0). Returns the job's final status. Exits
// with an error line when the master becomes unreachable.
proto::JobStatus WatchJob(client::Client& client, std::uint64_t job_id, bool json);

// Prints the best design, its cost and the evaluations CSV of a finished job.
void PrintResult(const proto::JobResult& result, bool json);

}  // namespace shepherd::cli
