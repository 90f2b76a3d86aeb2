// What the service's subcommands (submit, jobs, status, watch, result, cancel, workers, run)
// share: the --master/--json/--timeout options, a client, JSON output and the progress bar.
#pragma once

#include <cstdint>
#include <string>

#include "CLI/CLI.hpp"
#include "google/protobuf/message.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/service/client.h"

namespace shepherd::cli {

struct ServiceOptions {
  std::string master = "tcp://127.0.0.1:5555";
  bool json = false;
  int timeout_ms = 3000;
};

// Adds --master, --json and --timeout-ms to `command`.
void AddServiceOptions(CLI::App* command, ServiceOptions* options);

// One request to the master; on error prints one line and exits non-zero (ExitWithError).
proto::Envelope CallOrExit(service::Client& client, proto::Envelope request);

// The message as one line of JSON (proto field names, defaults included).
std::string ToJson(const google::protobuf::Message& message);

std::string JobStateName(proto::JobState state);  // "running", "done", ...
std::string MethodName(proto::Method method);     // "pistacchio", "evocmy", ...

// "[#######.......]  45%  450/1000 evaluations | best 3.000 | 210 ev/s | 2 workers"
std::string ProgressLine(const proto::JobStatus& status, int width = 30);

// Follows job `job_id` (0: every job) on the master's status socket, drawing the progress
// bar on stderr (or printing each event as JSON on stdout with `json`), until the job ends
// (never, with job_id 0). Returns the job's final status. Exits with an error line when the
// master becomes unreachable.
proto::JobStatus WatchJob(service::Client& client, std::uint64_t job_id, bool json);

// Prints the best design, its cost and the evaluations CSV of a finished job.
void PrintResult(const proto::JobResult& result, bool json);

}  // namespace shepherd::cli
