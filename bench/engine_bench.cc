// engine_bench: the longest single engine call the master's loop makes for one job (docs/service.md,
// "bounded work per request": no request may hold the loop for more than 50 ms). Drives one
// engine in-process with instant results (a cost from the controller's hash, so races eliminate)
// and times every call the master makes on its loop: CreateEngine (the submit's validation and the
// job's start), TakeReadyTasks, AddResult, SaveState (a checkpoint) and RestoreEngine (a restart).
//   engine_bench [--method pistacchio|evocmy] [--budget N] [--steps K] [--population P]
//                [--seeds-per-generation S]
// Prints, per kind of call, how many were made, the longest and the total, and which step held
// the longest TakeReadyTasks/AddResult round.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/engine/testing/task_digest.h"
#include "shepherd/job/job_spec.h"

namespace {

using namespace shepherd;
using Clock = std::chrono::steady_clock;

struct Timing {
  const char* name;
  long calls = 0;
  double max_ms = 0;
  double total_ms = 0;
  long max_at_step = -1;
  void Add(Clock::time_point start, long step) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    ++calls;
    total_ms += ms;
    if (ms > max_ms) {
      max_ms = ms;
      max_at_step = step;
    }
  }
  void Print() const {
    std::printf("%-15s calls=%-8ld max=%8.2f ms (step %ld)  total=%9.1f ms\n", name, calls, max_ms,
                max_at_step, total_ms);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string method = "pistacchio";
  std::int64_t budget = engine::kMaxBudget;
  long steps = 40;
  int population = 0, seeds = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--method") method = argv[i + 1];
    else if (flag == "--budget") budget = std::stoll(argv[i + 1]);
    else if (flag == "--steps") steps = std::stol(argv[i + 1]);
    else if (flag == "--population") population = std::stoi(argv[i + 1]);
    else if (flag == "--seeds-per-generation") seeds = std::stoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "engine_bench: unknown flag %s\n", flag.c_str());
      return 1;
    }
  }
  const proto::JobSpec spec = engine::testing::BenchJobSpec(method, budget, population, seeds);
  Timing create{"CreateEngine"}, take{"TakeReadyTasks"}, add{"AddResult"}, round{"step (take+add)"},
      save{"SaveState"}, restore{"RestoreEngine"};
  auto t0 = Clock::now();
  auto made = engine::CreateEngineForJob(spec);
  create.Add(t0, 0);
  if (!made.ok()) {
    std::fprintf(stderr, "engine_bench: %s\n", std::string(made.status().message()).c_str());
    return 1;
  }
  std::unique_ptr<engine::Engine> e = *std::move(made);
  // A digest of every task handed out, to compare two builds' behaviour (same job, same tasks).
  engine::testing::TaskDigest digest;
  for (long step = 1; step <= steps && !e->Done(); ++step) {
    const auto round_start = Clock::now();
    t0 = Clock::now();
    std::vector<engine::EvaluationTask> tasks = e->TakeReadyTasks();
    take.Add(t0, step);
    for (const engine::EvaluationTask& t : tasks) {
      digest.Add(t);
      const engine::EvaluationResult result = engine::testing::InstantResult(t);
      t0 = Clock::now();
      if (!e->AddResult(result).ok()) return 1;
      add.Add(t0, step);
    }
    round.Add(round_start, step);
    if (step % 50 == 0) {
      t0 = Clock::now();
      const proto::EngineState state = e->SaveState();
      save.Add(t0, step);
      t0 = Clock::now();
      auto back = engine::RestoreEngine(state);
      restore.Add(t0, step);
      if (!back.ok()) return 1;
    }
  }
  const engine::Progress p = e->GetProgress();
  std::printf("method=%s budget=%lld steps=%ld iteration=%d tasks=%lld digest=%016llx\n",
              method.c_str(), static_cast<long long>(budget), steps, p.iteration,
              static_cast<long long>(p.budget_used),
              static_cast<unsigned long long>(digest.value()));
  for (const Timing* t : {&create, &take, &add, &save, &restore, &round}) t->Print();
  return 0;
}
