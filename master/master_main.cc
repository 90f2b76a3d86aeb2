#include "shepherd/master/master_main.h"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

#include "CLI/CLI.hpp"
#include "shepherd/command_line/command_line.h"
#include "shepherd/common/endpoint.h"
#include "shepherd/common/log.h"
#include "shepherd/service/master.h"

namespace shepherd::master {
namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }
}  // namespace

int MasterMain(int argc, char** argv, std::string_view name, service::EngineFactory engines) {
  const std::string program(name);
  CLI::App app{program + ": owns design jobs and dispatches evaluations to workers"};
  service::MasterOptions options;
  options.engines = std::move(engines);
  std::string log_level = "info";
  app.add_option("--listen", options.listen_endpoint, "ROUTER endpoint for workers and clients")
      ->capture_default_str();
  app.add_option("--status", options.status_endpoint, "PUB endpoint for status events")
      ->capture_default_str();
  app.add_option("--state-dir", options.state_dir, "job store and exports")->required();
  app.add_flag("--accept-empty-state", options.accept_empty_state,
               "start although the state directory held jobs and lost its database (or its "
               "write-ahead log after an unclean stop); without it the master refuses");
  app.add_option("--heartbeat-ms", options.heartbeat_interval_ms, "heartbeat interval")
      ->capture_default_str()
      ->check(command_line::PositiveInteger());
  app.add_option("--liveness", options.liveness,
                 "missed heartbeats before a worker is declared dead")
      ->capture_default_str()
      ->check(command_line::PositiveInteger());
  app.add_option("--checkpoint-ms", options.checkpoint_interval_ms,
                 "engine checkpoint interval")
      ->capture_default_str()
      ->check(command_line::PositiveInteger());
  app.add_option("--max-batch", options.max_batch, "evaluations per dispatch message")
      ->capture_default_str()
      ->check(command_line::PositiveInteger());
  app.add_option("--max-open-jobs", options.max_open_jobs,
                 "queued + running jobs of all clients together; more are refused (0: no limit)")
      ->capture_default_str()
      ->check(command_line::NonNegativeInteger());
  app.add_option("--max-open-jobs-per-client", options.max_open_jobs_per_client,
                 "queued + running jobs of one client (its CURVE key, else its IP address); "
                 "more are refused (0: no limit)")
      ->capture_default_str()
      ->check(command_line::NonNegativeInteger());
  app.add_option("--max-evaluations-per-job", options.max_evaluations_per_job,
                 "evaluations one job may hold in the master; a job whose engine steps are "
                 "larger is refused or fails (0: no limit)")
      ->capture_default_str()
      ->check(command_line::NonNegativeInteger());
  app.add_option("--curve-secret-key", options.curve.secret_key_file,
                 "the master's key pair file (NAME.key of shepherd keygen): every socket uses "
                 "CURVE (docs/security.md)");
  app.add_option("--curve-allowed-dir", options.curve.allowed_keys_dir,
                 "folder of the allowed workers' and clients' public keys (*.pub; the file name "
                 "is the peer's name): keys in DIR/workers only run as workers, keys in "
                 "DIR/clients only act as clients, keys in DIR itself both; re-read when a peer "
                 "connects");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off")
      ->capture_default_str();
  if (auto code = command_line::Parse(app, argc, argv, program)) return *code;
  for (const auto& [flag, endpoint] : {std::pair<const char*, const std::string*>{
                                           "--listen", &options.listen_endpoint},
                                       {"--status", &options.status_endpoint}}) {
    if (absl::Status st = ValidateEndpoint(*endpoint); !st.ok()) {
      std::cerr << program << ": " << flag << ": " << st.message() << "\n";
      return EXIT_FAILURE;
    }
  }
  if (absl::Status st = InitLogging(log_level, program); !st.ok()) {
    std::cerr << program << ": " << st.message() << "\n";
    return EXIT_FAILURE;
  }
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGPIPE, SIG_IGN);
  auto master = service::Master::Create(options);
  if (!master.ok()) {
    std::cerr << program << ": " << master.status().message() << "\n";
    return EXIT_FAILURE;
  }
  absl::Status st = (*master)->Run(g_stop);
  if (!st.ok()) {
    std::cerr << program << ": " << st.message() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

}  // namespace shepherd::master
