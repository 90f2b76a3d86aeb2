// Benchmarks of the design service (docs/service.md), as processes on loopback:
//   master_bench throughput [--workers K] [--threads T] [--budget N]
//                           [--engine synthetic|evocmy|pistacchio]
//       master throughput with zero-cost workers (shepherd-worker --zero-cost), and the master's
//       CPU per evaluation
//   master_bench cluster [--cores C] [--emulate-ms M] [--jobs J] [--seconds S]
//                        [--threads-per-node T]
//       an emulated cluster: C cores in nodes of T (default 32), one shepherd-worker-emulator
//       process answering each evaluation after M ms with the zero-cost result, J
//       paper-protocol jobs kept open (Pistacchio and EvoCMY alternating, budget 100 000 each;
//       a finished one is replaced); over a window of S seconds: evaluations/s against the
//       ideal C x 1000 / M, the master's and the emulator's CPU, the time from a node's result
//       message to its next batch (median, p99)
//   master_bench curve [--jobs J] [--seconds S] [--threads-per-node T]
//       `cluster` at 16 to 4 096 cores, 8 ms and 4 ms, one Markdown row a point
//   master_bench scaling [--budget N]
//       real simulations: evaluations/s with K = 1 and 2 single-thread workers
//   master_bench overhead [--budget N] [--threads T]
//       real simulations, one worker of T threads (default 1, the worst case: fewest results a
//       message); the CPU lines hold for any T, the wall-time lines only for T = 1: the share of wall time that is not
//       simulation (protocol, ZeroMQ, journal, engine), and the same evaluations run directly
// The shepherd-master (shepherd-master-testing for --engine synthetic) and shepherd-worker
// binaries are taken from this build tree.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "shepherd/client/client.h"
#include "shepherd/engine/engine.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/job.pb.h"
#include "shepherd/service/job_store.h"
#include "shepherd/common/scenario.h"
#include "shepherd/common/subprocess.h"

namespace {

namespace fs = std::filesystem;
using namespace shepherd;

fs::path BuildDir() { return fs::read_symlink("/proc/self/exe").parent_path().parent_path(); }

// A child with stdout and stderr in `log` (truncated); exits the benchmark if it cannot start.
Subprocess Spawn(std::vector<std::string> args, const std::string& log) {
  SpawnOptions options;
  options.argv = std::move(args);
  options.stdout_file = log;
  options.append = false;
  options.stderr_to_stdout = true;
  auto child = Subprocess::Spawn(options);
  if (!child.ok()) {
    std::fprintf(stderr, "%s\n", std::string(child.status().message()).c_str());
    std::exit(1);
  }
  return *std::move(child);
}

// CPU seconds (user + system) a live process has used so far.
// CPU time of every thread of `pid` (the ZeroMQ I/O threads included), in nanoseconds from
// /proc/PID/task/*/schedstat: clock ticks (10 ms) are too coarse for a master that uses a
// fraction of a second over a whole job.
double CpuSeconds(pid_t pid) {
  double total_ns = 0;
  std::error_code ec;
  for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::ifstream in(task.path() / "schedstat");
    double on_cpu_ns = 0;
    if (in >> on_cpu_ns) total_ns += on_cpu_ns;
  }
  return total_ns / 1e9;
}

void Stop(std::vector<Subprocess>& children) {
  for (Subprocess& c : children) c.Signal(SIGTERM);
  for (Subprocess& c : children) c.Wait();
  children.clear();
}

struct Service {
  std::string dir;
  std::string listen;
  std::vector<Subprocess> pids;  // the master first, then the workers
};

Service StartService(const std::string& name, bool synthetic_engine, int workers, int threads,
                     bool zero_cost) {
  Service s;
  s.dir = (fs::temp_directory_path() / ("shepherd-bench-" + name + "-" + std::to_string(getpid())))
              .string();
  fs::remove_all(s.dir);
  fs::create_directories(s.dir);
  // The synthetic engine is test code: only shepherd-master-testing has it.
  const char* master =
      synthetic_engine ? "master/shepherd-master-testing" : "master/shepherd-master";
  // A wrapper for profiles, e.g. SHEPHERD_BENCH_MASTER_PREFIX="valgrind --tool=callgrind".
  std::vector<std::string> args;
  if (const char* prefix = std::getenv("SHEPHERD_BENCH_MASTER_PREFIX")) {
    std::istringstream words(prefix);
    for (std::string w; words >> w;) args.push_back(w);
  }
  const std::vector<std::string> master_args = {(BuildDir() / master).string(),
                                   "--listen", "tcp://127.0.0.1:*", "--status",
                                   "tcp://127.0.0.1:*", "--state-dir", s.dir, "--log-level",
                                   "warn"};
  args.insert(args.end(), master_args.begin(), master_args.end());
  // Extra master flags, e.g. SHEPHERD_BENCH_MASTER_ARGS="--max-open-jobs-per-client 32".
  if (const char* extra = std::getenv("SHEPHERD_BENCH_MASTER_ARGS")) {
    std::istringstream words(extra);
    for (std::string w; words >> w;) args.push_back(w);
  }
  s.pids.push_back(Spawn(args, s.dir + "/master.log"));
  for (int i = 0; i < 3000 && s.listen.empty(); ++i) {
    std::ifstream in(s.dir + "/master.endpoints");
    in >> s.listen;
    if (s.listen.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (int w = 0; w < workers; ++w) {
    std::vector<std::string> wargs = {(BuildDir() / "worker/shepherd-worker").string(),
                                      "--master", s.listen, "--threads", std::to_string(threads),
                                      "--log-level", "warn"};
    if (zero_cost) wargs.push_back("--zero-cost");
    // Extra worker flags for experiments, e.g. SHEPHERD_BENCH_WORKER_ARGS="--prefetch 2".
    if (const char* extra = std::getenv("SHEPHERD_BENCH_WORKER_ARGS")) {
      std::istringstream words(extra);
      for (std::string w; words >> w;) wargs.push_back(w);
    }
    s.pids.push_back(Spawn(wargs, s.dir + "/worker" + std::to_string(w) + ".log"));
  }
  // Let the workers connect, so that the timed part is the job only.
  client::Client client(s.listen, 3000);
  for (int i = 0; i < 500; ++i) {
    proto::Envelope req;
    req.mutable_list_workers();
    auto reply = client.Call(req);
    if (reply.ok() && reply->list_workers_reply().workers_size() == workers) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return s;
}

struct JobRun {
  double seconds = 0;
  std::int64_t results = 0;
  std::uint64_t job = 0;
  double master_seconds = 0;
};

JobRun RunJob(const Service& s, const proto::JobSpec& spec) {
  client::Client client(s.listen, 10000);
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = spec;
  const auto start = std::chrono::steady_clock::now();
  auto reply = client.Call(submit);
  if (!reply.ok()) {
    std::fprintf(stderr, "submit: %s\n", std::string(reply.status().message()).c_str());
    std::exit(1);
  }
  JobRun run;
  run.job = reply->submit_job_reply().job_id();
  for (;;) {
    proto::Envelope req;
    req.mutable_get_job_status()->set_job_id(run.job);
    auto st = client.Call(req);
    if (st.ok() && (st->job_status().state() == proto::JOB_DONE ||
                    st->job_status().state() == proto::JOB_FAILED)) {
      run.results = st->job_status().results();
      // The master's own clock: submission to the last result (not this loop's polling).
      run.master_seconds = static_cast<double>(st->job_status().finished_unix_ms() -
                                               st->job_status().created_unix_ms()) / 1000.0;
      if (st->job_status().state() == proto::JOB_FAILED) {
        std::fprintf(stderr, "job failed: %s\n", st->job_status().error().c_str());
        std::exit(1);
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  run.seconds = run.master_seconds > 0
                    ? run.master_seconds
                    : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

proto::JobSpec EvoJob(std::int64_t budget, int population, int seeds) {
  proto::JobSpec spec;
  spec.set_name("bench");
  spec.set_method(proto::METHOD_EVOCMY);
  spec.set_scenario("herding-c2");
  spec.set_budget(budget);
  spec.set_seed(1);
  spec.mutable_engine()->mutable_evolution()->set_population(population);
  spec.mutable_engine()->mutable_evolution()->set_elites(std::max(1, population / 5));
  spec.mutable_engine()->mutable_evolution()->set_seeds_per_generation(seeds);
  return spec;
}

void Throughput(int workers, int threads, std::int64_t budget, const std::string& engine) {
  const bool synthetic = engine == "synthetic";
  Service s = StartService("throughput", synthetic, workers, threads, true);
  // Generations of 100 x 10 evaluations (EvoCMY's shape) for the synthetic and EvoCMY engines;
  // Iterated F-race with its defaults for pistacchio.
  proto::JobSpec spec = EvoJob(budget, 100, 10);
  if (engine == "pistacchio") {
    spec = proto::JobSpec();
    spec.set_name("bench");
    spec.set_method(proto::METHOD_PISTACCHIO);
    spec.set_scenario("herding-c2");
    spec.set_budget(budget);
    spec.set_seed(1);
  }
  const double master0 = CpuSeconds(s.pids[0].pid());
  JobRun run = RunJob(s, spec);
  const double master_cpu = CpuSeconds(s.pids[0].pid()) - master0;
  std::printf("throughput engine=%s zero-cost workers=%d x %d threads evaluations=%lld "
              "seconds=%.3f evaluations/s=%.0f master_cpu=%.3fs (%.1f us/evaluation)\n",
              engine.c_str(), workers, threads, static_cast<long long>(run.results), run.seconds,
              static_cast<double>(run.results) / run.seconds, master_cpu,
              1e6 * master_cpu / static_cast<double>(run.results));
  Stop(s.pids);
}

double Scaling(int workers, std::int64_t budget) {
  Service s = StartService("scaling", false, workers, 1, false);
  JobRun run = RunJob(s, EvoJob(budget, 50, 4));
  const double rate = static_cast<double>(run.results) / run.seconds;
  std::printf("scaling workers=%d (1 thread each) evaluations=%lld seconds=%.3f "
              "evaluations/s=%.2f\n",
              workers, static_cast<long long>(run.results), run.seconds, rate);
  Stop(s.pids);
  return rate;
}

// A paper-protocol design run (Pistacchio and EvoCMY alternating, budget 100 000) for `cluster`.
std::uint64_t SubmitPaperJob(client::Client& client, int k) {
  proto::JobSpec spec;
  spec.set_name("cluster");
  // SHEPHERD_BENCH_METHOD=pistacchio or evocmy: every job of that method (profiles).
  const char* only = std::getenv("SHEPHERD_BENCH_METHOD");
  const bool pistacchio = only != nullptr ? std::string(only) == "pistacchio" : k % 2 == 0;
  spec.set_method(pistacchio ? proto::METHOD_PISTACCHIO : proto::METHOD_EVOCMY);
  spec.set_scenario("herding-c2");
  spec.set_budget(100000);
  spec.set_seed(static_cast<std::uint64_t>(k + 1));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = spec;
  auto reply = client.Call(submit);
  if (!reply.ok() || !reply->has_submit_job_reply()) {
    std::fprintf(stderr, "submit failed: %s\n",
                 reply.ok() ? reply->DebugString().c_str()
                            : std::string(reply.status().message()).c_str());
    std::exit(1);
  }
  return reply->submit_job_reply().job_id();
}

// The results of every job so far; a finished job is replaced by a new one (as
// `shepherd experiment --jobs-at-once J` keeps J open).
std::int64_t ResultsKeepingJobsOpen(client::Client& client, std::vector<std::uint64_t>& ids,
                                    std::vector<bool>& open, int& submitted) {
  std::int64_t total = 0;
  const std::size_t n = ids.size();
  for (std::size_t i = 0; i < n; ++i) {
    proto::Envelope req;
    req.mutable_get_job_status()->set_job_id(ids[i]);
    auto st = client.Call(req);
    if (!st.ok()) continue;
    total += st->job_status().results();
    const proto::JobState state = st->job_status().state();
    if (open[i] && state != proto::JOB_QUEUED && state != proto::JOB_RUNNING) {
      open[i] = false;
      ids.push_back(SubmitPaperJob(client, submitted++));
      open.push_back(true);
    }
  }
  return total;
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  in >> one >> five >> fifteen;
  char text[64];
  std::snprintf(text, sizeof(text), "%.2f %.2f %.2f", one, five, fifteen);
  return text;
}

// One point of the curve: `cores` emulated cores (nodes of `threads_per_node`, one
// shepherd-worker-emulator process), evaluations of `emulate_ms`, `jobs` paper-protocol jobs kept
// open, a window of `seconds`. Prints one line (and a Markdown row when `table`).
void Cluster(int cores, double emulate_ms, int jobs, double seconds, int threads_per_node,
             bool table) {
  const int threads = std::min(cores, threads_per_node);
  const int nodes = (cores + threads - 1) / threads;
  cores = nodes * threads;
  Service s = StartService("cluster", false, 0, 1, false);
  const std::string stats = s.dir + "/emulator.stats";
  char ms_text[32];
  std::snprintf(ms_text, sizeof(ms_text), "%g", emulate_ms);
  std::vector<std::string> eargs = {(BuildDir() / "worker/shepherd-worker-emulator").string(),
                                    "--master", s.listen, "--nodes", std::to_string(nodes),
                                    "--threads", std::to_string(threads), "--evaluation-ms",
                                    ms_text, "--stats-file", stats};
  // The worker's knobs, e.g. SHEPHERD_BENCH_WORKER_ARGS="--prefetch 2 --result-linger-ms 10".
  if (const char* extra = std::getenv("SHEPHERD_BENCH_WORKER_ARGS")) {
    std::istringstream words(extra);
    for (std::string w; words >> w;) eargs.push_back(w);
  }
  s.pids.push_back(Spawn(eargs, s.dir + "/emulator.log"));
  const pid_t emulator = s.pids[1].pid();
  client::Client client(s.listen, 10000);
  for (int i = 0; i < 1000; ++i) {
    proto::Envelope req;
    req.mutable_list_workers();
    auto reply = client.Call(req);
    if (reply.ok() && reply->list_workers_reply().workers_size() == nodes) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::vector<std::uint64_t> ids;
  std::vector<bool> open;
  int submitted = 0;
  for (int j = 0; j < jobs; ++j) {
    ids.push_back(SubmitPaperJob(client, submitted++));
    open.push_back(true);
  }
  auto poll_for = [&](double span) {
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(span);
    std::int64_t results = 0;
    do {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      results = ResultsKeepingJobsOpen(client, ids, open, submitted);
    } while (std::chrono::steady_clock::now() < until);
    return results;
  };
  // Warm-up: the engines' first tasks, the nodes' queues filled.
  poll_for(std::max(2.0, 0.004 * emulate_ms * 100));
  const std::int64_t results0 = ResultsKeepingJobsOpen(client, ids, open, submitted);
  // A master run under `valgrind --tool=callgrind --instr-atstart=no` (see
  // SHEPHERD_BENCH_MASTER_PREFIX) counts the window's instructions only.
  const bool callgrind = std::getenv("SHEPHERD_BENCH_CALLGRIND_WINDOW") != nullptr;
  const std::string callgrind_control =
      "callgrind_control -i %s " + std::to_string(s.pids[0].pid()) + " > /dev/null";
  auto instrument = [&](const char* on_off) {
    char command[256];
    std::snprintf(command, sizeof(command), callgrind_control.c_str(), on_off);
    if (std::system(command) != 0) std::fprintf(stderr, "cluster: %s failed\n", command);
  };
  if (callgrind) instrument("on");
  kill(emulator, SIGUSR1);
  const double master0 = CpuSeconds(s.pids[0].pid());
  const double emulator0 = CpuSeconds(emulator);
  const auto start = std::chrono::steady_clock::now();
  poll_for(seconds);
  kill(emulator, SIGUSR2);
  if (callgrind) instrument("off");
  const double window =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double master_cpu = CpuSeconds(s.pids[0].pid()) - master0;
  const double emulator_cpu = CpuSeconds(emulator) - emulator0;
  const std::int64_t results1 = ResultsKeepingJobsOpen(client, ids, open, submitted);
  std::map<std::string, double> e;
  for (int i = 0; i < 300 && e.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream in(stats);
    std::string key;
    for (double v; in >> key >> v;) e[key] = v;
  }
  const std::string load = LoadAverage();
  Stop(s.pids);
  fs::remove_all(s.dir);
  if (e.empty()) {
    std::fprintf(stderr, "cluster: the emulator wrote no figures (%s)\n", stats.c_str());
    std::exit(1);
  }
  const double rate = static_cast<double>(results1 - results0) / window;
  const double ideal = cores * 1000.0 / emulate_ms;
  const double busy = e["busy_core_seconds"] / (cores * e["window_seconds"]);
  std::printf("cluster cores=%d (%d nodes x %d) emulate-ms=%g jobs=%d (%d submitted) window=%.1fs "
              "evaluations/s=%.0f ideal=%.0f efficiency=%.1f%% cores_busy=%.1f%% "
              "master_cpu=%.0f%% emulator_cpu=%.0f%% result->next_batch median=%.2fms "
              "p99=%.2fms emulator_late p99=%.2fms messages/s in=%.0f out=%.0f load=%s\n",
              cores, nodes, threads, emulate_ms, jobs, submitted, window, rate, ideal,
              100 * rate / ideal, 100 * busy, 100 * master_cpu / window,
              100 * emulator_cpu / window, e["gap_median_ms"], e["gap_p99_ms"],
              e["late_p99_ms"], e["messages_in"] / e["window_seconds"],
              e["messages_out"] / e["window_seconds"], load.c_str());
  if (table) {
    std::printf("| %d | %g ms | %.0f | %.0f | **%.0f %%** | %.0f %% | %.0f %% | %.2f / %.2f ms | %s |\n",
                cores, emulate_ms, rate, ideal, 100 * rate / ideal, 100 * master_cpu / window,
                100 * emulator_cpu / window, e["gap_median_ms"], e["gap_p99_ms"], load.c_str());
  }
  std::fflush(stdout);
}

// A job run on a one-worker service, with the CPU its master and its worker used for the job
// only (not start-up): the differences over the job.
struct MeasuredJob {
  JobRun run;
  double master_cpu = 0, worker_cpu = 0;
};

MeasuredJob RunMeasuredJob(Service& s, const proto::JobSpec& spec) {
  const double master0 = CpuSeconds(s.pids[0].pid());
  const double worker0 = CpuSeconds(s.pids[1].pid());
  MeasuredJob m;
  m.run = RunJob(s, spec);
  m.master_cpu = CpuSeconds(s.pids[0].pid()) - master0;
  m.worker_cpu = CpuSeconds(s.pids[1].pid()) - worker0;
  Stop(s.pids);
  return m;
}

void Overhead(std::int64_t budget, int threads) {
  const proto::JobSpec spec = EvoJob(budget, 50, 4);
  Service s = StartService("overhead", false, 1, threads, false);
  const MeasuredJob real = RunMeasuredJob(s, spec);
  const JobRun& run = real.run;
  const double master_cpu = real.master_cpu;
  const double worker_cpu = real.worker_cpu;
  // The worker's protocol work alone: the same job with the zero-cost evaluator.
  Service z = StartService("overhead-zero", false, 1, threads, true);
  const MeasuredJob zero_cost = RunMeasuredJob(z, spec);
  const JobRun& zero = zero_cost.run;
  const double zero_worker_cpu = zero_cost.worker_cpu;
  const double zero_master_cpu = zero_cost.master_cpu;
  auto store = service::JobStore::Open(s.dir + "/jobs.db");
  auto records = (*store)->LoadEvaluations(run.job);
  double simulated = 0;
  for (const auto& r : *records) simulated += r.wall_seconds;
  // The same evaluations, run directly on this thread (no service at all).
  const auto start = std::chrono::steady_clock::now();
  for (const auto& r : *records) {
    eval::EvaluationRequest req;
    req.controller = r.controller;
    req.scenario = *shepherd::ParseScenario(r.instance);
    req.seed = r.seed;
    auto out = eval::Evaluate(req);
    if (!out.ok() || out->cost != r.cost) {
      std::fprintf(stderr, "direct evaluation differs from the service's\n");
      std::exit(1);
    }
  }
  const double direct =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(records->size());
  std::printf("overhead evaluations=%.0f service_wall=%.3fs (%.3f ms/evaluation) "
              "simulation_in_worker=%.3fs direct=%.3fs (%.3f ms/evaluation)\n",
              n, run.seconds, 1000 * run.seconds / n, simulated, direct, 1000 * direct / n);
  std::printf("overhead service_wall/simulation_in_worker - 1 = %.2f%%; service_wall/direct - 1 = "
              "%.2f%%\n",
              100 * (run.seconds / simulated - 1), 100 * (run.seconds / direct - 1));
  const double worker_protocol = zero_worker_cpu / static_cast<double>(zero.results);
  const double simulation_cpu = worker_cpu / n - worker_protocol;
  const double master_per_eval = master_cpu / n;
  std::printf("overhead cpu: master %.1f us/evaluation, worker protocol %.1f us/evaluation, "
              "simulation %.3f ms/evaluation -> service overhead %.3f%% of an evaluation\n",
              1e6 * master_per_eval, 1e6 * worker_protocol, 1e3 * simulation_cpu,
              100 * (master_per_eval + worker_protocol) / simulation_cpu);
  // The same job against a zero-cost worker (hundreds of results a message): what the master
  // spends per evaluation itself (engine, journal rows, encoding); the rest of the figure above
  // is per message (wake-ups, one transaction a result message).
  std::printf("overhead cpu: master %.1f us/evaluation when results come in large batches "
              "(zero-cost worker)\n",
              1e6 * zero_master_cpu / static_cast<double>(zero.results));
}

// The journal alone: one transaction per result (what a lone result batch costs the master).
void Store() {
  const std::string dir = (fs::temp_directory_path() / ("shepherd-bench-store-" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto store = service::JobStore::Open(dir + "/jobs.db");
  const std::string genome(4000, '1');  // the size of an EvoCMY genome line
  for (int batch : {1, 16, 256}) {
    const int n = 4096;
    const auto start = std::chrono::steady_clock::now();
    std::vector<shepherd::EvaluationRecord> records(batch);
    for (int i = 0; i < n; i += batch) {
      for (int k = 0; k < batch; ++k) {
        shepherd::EvaluationRecord& r = records[k];
        r.job_id = static_cast<std::uint64_t>(batch);
        r.evaluation_id = static_cast<std::uint64_t>(i + k);
        r.candidate = r.evaluation_id / 10;
        r.instance = "herding-c2";
        r.controller = genome;
        r.worker = "bench";
      }
      if (!(*store)->AppendEvaluations(records).ok()) std::exit(1);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("store results_per_transaction=%d %.1f us/result\n", batch, 1e6 * s / n);
  }
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  std::string what = argc > 1 ? argv[1] : "all";
  int workers = 1;
  int threads = 1;  // overhead: simulation threads of its one worker
  std::int64_t budget = 0;
  std::string engine = "synthetic";
  int cores = 16, jobs = 16, threads_per_node = 32;
  double emulate_ms = 8;
  double seconds = 20;
  for (int i = 2; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--workers") workers = std::stoi(argv[i + 1]);
    else if (flag == "--budget") budget = std::stoll(argv[i + 1]);
    else if (flag == "--threads") threads = std::stoi(argv[i + 1]);
    else if (flag == "--engine") engine = argv[i + 1];
    else if (flag == "--cores") cores = std::stoi(argv[i + 1]);
    else if (flag == "--emulate-ms") emulate_ms = std::stod(argv[i + 1]);
    else if (flag == "--threads-per-node") threads_per_node = std::stoi(argv[i + 1]);
    else if (flag == "--jobs") jobs = std::stoi(argv[i + 1]);
    else if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
    else {
      std::fprintf(stderr, "master_bench: unknown flag %s\n", flag.c_str());
      return 1;
    }
  }
  signal(SIGPIPE, SIG_IGN);
  if (what == "throughput" || what == "all") {
    Throughput(workers, threads, budget > 0 ? budget : 1000000, engine);
  }
  if (what == "cluster") Cluster(cores, emulate_ms, jobs, seconds, threads_per_node, false);
  if (what == "curve") {
    for (double ms : {8.0, 4.0}) {
      for (int c : {16, 64, 256, 1024, 2048, 4096}) {
        Cluster(c, ms, jobs, seconds, threads_per_node, true);
      }
    }
  }
  if (what == "scaling" || what == "all") {
    const std::int64_t b = budget > 0 ? budget : 800;
    const double one = Scaling(1, b);
    const double two = Scaling(2, b);
    std::printf("scaling efficiency K=2: %.1f%% of 2 x one worker\n", 100 * two / (2 * one));
  }
  if (what == "overhead" || what == "all") Overhead(budget > 0 ? budget : 1000, threads);
  if (what == "store" || what == "all") Store();
  return 0;
}
