// shepherd-worker-emulator: an emulated cluster of zero-cost workers in one process, for
// benchmarks of the master (bench/master_bench cluster, docs/performance.md).
//   shepherd-worker-emulator --master tcp://HOST:PORT --nodes N --threads K --evaluation-ms M
//                            [--prefetch P] [--result-linger-ms L] [--stats-file FILE]
// SIGUSR1 starts a measurement window, SIGUSR2 ends it and writes its figures to FILE;
// SIGTERM or SIGINT stops it.
#include <csignal>
#include <cstdlib>
#include <iostream>

#include "CLI/CLI.hpp"
#include "shepherd/command_line/command_line.h"
#include "shepherd/common/log.h"
#include "shepherd/sim/numeric_platform.h"
#include "shepherd/worker/testing/emulator.h"
#include "shepherd/worker/worker.h"

namespace {
std::atomic<bool> g_stop{false};
shepherd::worker::testing::Emulator* g_emulator = nullptr;
void OnStop(int) { g_stop.store(true); }
void OnWindow(int sig) {
  if (g_emulator == nullptr) return;
  if (sig == SIGUSR1) g_emulator->StartWindow();
  if (sig == SIGUSR2) g_emulator->EndWindow();
}
}  // namespace

int main(int argc, char** argv) {
  namespace cl = shepherd::command_line;
  CLI::App app{"shepherd-worker-emulator: N emulated worker nodes of K cores in one thread, "
               "answering each evaluation with the zero-cost result after M ms (benchmarks)"};
  shepherd::worker::testing::EmulatorOptions o;
  std::string log_level = "warn";
  app.add_option("--master", o.master_endpoint, "the master's address")->capture_default_str();
  app.add_option("--nodes", o.nodes, "emulated workers (one connection each)")
      ->capture_default_str()
      ->check(cl::IntegerRange(1, 65536));
  app.add_option("--threads", o.threads, "emulated cores a node")
      ->capture_default_str()
      ->check(cl::IntegerRange(1, shepherd::worker::kMaxThreads));
  app.add_option("--prefetch", o.prefetch, "evaluations held a core (as shepherd-worker's)")
      ->capture_default_str()
      ->check(cl::IntegerRange(1, shepherd::worker::kMaxPrefetch));
  app.add_option("--evaluation-ms", o.evaluation_ms, "emulated time of each evaluation")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 3.6e6));
  app.add_option("--result-linger-ms", o.result_linger_ms,
                 "hold finished results up to this long (as shepherd-worker's)")
      ->capture_default_str()
      ->check(cl::NonNegativeInteger());
  app.add_option("--id-prefix", o.id_prefix, "node ids are PREFIX-0, PREFIX-1, ...");
  app.add_option("--stats-file", o.stats_file,
                 "where SIGUSR2 writes the figures of the window SIGUSR1 started");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off")
      ->capture_default_str();
  if (auto code = cl::Parse(app, argc, argv, "shepherd-worker-emulator")) return *code;
  if (absl::Status st = shepherd::InitLogging(log_level, "shepherd-worker-emulator"); !st.ok()) {
    std::cerr << "shepherd-worker-emulator: " << st.message() << "\n";
    return EXIT_FAILURE;
  }
  o.numeric_platform = shepherd::sim::NumericPlatform();
  shepherd::worker::testing::Emulator emulator(o);
  g_emulator = &emulator;
  std::signal(SIGTERM, OnStop);
  std::signal(SIGINT, OnStop);
  std::signal(SIGUSR1, OnWindow);
  std::signal(SIGUSR2, OnWindow);
  absl::Status st = emulator.Run(g_stop);
  g_emulator = nullptr;
  if (!st.ok()) {
    std::cerr << "shepherd-worker-emulator: " << st.message() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
