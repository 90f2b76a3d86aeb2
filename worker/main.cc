// shepherd-worker: runs evaluations for a Shepherd master.
//   shepherd-worker --master tcp://HOST:PORT [--threads K] [--zero-cost | --emulate-ms N]
//                   [--log-level L]
//                   [--curve-master-key MASTER.pub --curve-key WORKER.key]
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "CLI/CLI.hpp"
#include "shepherd/command_line/command_line.h"
#include "shepherd/common/log.h"
#include "shepherd/sim/numeric_platform.h"
#include "shepherd/worker/worker.h"
#include "spdlog/spdlog.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shepherd-worker: runs simulations for a Shepherd master (stateless)"};
  shepherd::worker::WorkerOptions options;
  options.threads = static_cast<int>(std::clamp(
      std::thread::hardware_concurrency(), 1u, static_cast<unsigned>(shepherd::worker::kMaxThreads)));
  int prefetch = 0;
  std::string log_level = "info";
  app.add_option("--master", options.master_endpoint, "the master's address")
      ->capture_default_str();
  app.add_option("--threads", options.threads, "simulation threads (default: one per core)")
      ->check(shepherd::command_line::IntegerRange(1, shepherd::worker::kMaxThreads));
  app.add_flag("--zero-cost", options.zero_cost,
               "answer with the synthetic evaluator, instantly (benchmarks of the service)");
  int emulate_ms = 0;
  app.add_option("--emulate-ms", emulate_ms,
                 "answer with the synthetic evaluator after sleeping N ms an evaluation, on the "
                 "simulation threads (an emulated cluster: many threads on few cores)")
      ->check(shepherd::command_line::IntegerRange(1, 600000))
      ->excludes("--zero-cost");
  app.add_option("--prefetch", prefetch,
                 "evaluations held per thread (default 8; 512 with --zero-cost)")
      ->check(shepherd::command_line::IntegerRange(1, shepherd::worker::kMaxPrefetch));
  app.add_option("--result-linger-ms", options.result_linger_ms,
                 "hold finished results up to this long to send them together, while every "
                 "thread still has queued work (0: send each at once)")
      ->capture_default_str()
      ->check(shepherd::command_line::NonNegativeInteger());
  app.add_option("--id", options.worker_id, "worker id (default host:pid:random)");
  std::string curve_master_key, curve_key;
  app.add_option("--curve-master-key", curve_master_key,
                 "the master's public key file (its .pub): connect with CURVE (docs/security.md)")
      ->envname("SHEPHERD_CURVE_MASTER_KEY");
  app.add_option("--curve-key", curve_key,
                 "this worker's key pair file (NAME.key of shepherd keygen; NAME.pub must be in "
                 "the master's allowed folder)")
      ->envname("SHEPHERD_CURVE_KEY");
  bool print_platform = false;
  app.add_flag("--numeric-platform", print_platform,
               "print this machine's numeric platform (C library, maths variant, probe) and exit; "
               "a master takes workers of one platform only (docs/determinism.md)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off")
      ->capture_default_str();
  if (auto code = shepherd::command_line::Parse(app, argc, argv, "shepherd-worker")) return *code;
  if (print_platform) {
    std::cout << shepherd::sim::NumericPlatform() << "\n";
    return EXIT_SUCCESS;
  }
  options.numeric_platform = shepherd::sim::NumericPlatform();
  options.prefetch = prefetch > 0 ? prefetch : (options.zero_cost ? 512 : 8);
  if (emulate_ms > 0) {
    // Sleeps, not spins: the thread stands for a core that simulates for N ms.
    options.evaluate = [instant = shepherd::worker::ZeroCostEvaluator(),
                        wait = std::chrono::milliseconds(emulate_ms)](
                           const shepherd::proto::Evaluation& e,
                           const shepherd::proto::SimulationSettings& s) {
      std::this_thread::sleep_for(wait);
      return instant(e, s);
    };
  }
  if (absl::Status st = shepherd::InitLogging(log_level, "shepherd-worker"); !st.ok()) {
    std::cerr << "shepherd-worker: " << st.message() << "\n";
    return EXIT_FAILURE;
  }
  auto curve = shepherd::LoadCurveClientKeys(curve_master_key, curve_key);
  if (!curve.ok()) {
    std::cerr << "shepherd-worker: " << curve.status().message() << "\n";
    return EXIT_FAILURE;
  }
  options.curve = *curve;
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  shepherd::worker::Worker worker(options);
  absl::Status st = worker.Run(g_stop);
  if (!st.ok()) {
    std::cerr << "shepherd-worker: " << st.message() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
