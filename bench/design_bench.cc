// The designs that experiments run, one episode each: CPU per episode by method, and each
// episode's score for before/after comparisons. See docs/performance.md ("Designed controllers").
//   build/bench/design_bench [--dir DIR] [--every N] [--seed S] [--repeat R] [--scores]
// DIR (default docs/results/large/designs) holds METHOD-SCENARIO-RUN.fsm / .genome files;
// every N-th file in name order is run (default 1: all), each through eval::Evaluate (the
// worker's path: parsing, placement, 1200 control steps, scoring) on seed S (default 1), R
// times (default 1; the design's CPU is the least of its R). Prints one line a design
// (with --scores: the score to 17 digits) and the medians by method; `designed` is the median
// over every method except R-Walk, the figure bench/designs_vs_box2d.py compares with Box2D.
#include <time.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "shepherd/common/scenario.h"
#include "shepherd/eval/evaluate.h"

namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Design {
  std::string file, method, scenario, text;
};

// "evocmy-herding-c1-3.genome" -> method "evocmy", scenario "herding-c1".
bool SplitName(const std::string& name, std::string& method, std::string& scenario) {
  const std::size_t first = name.find('-');
  const std::size_t last = name.rfind('-');
  if (first == std::string::npos || last == std::string::npos || last <= first) return false;
  method = name.substr(0, first);
  scenario = name.substr(first + 1, last - first - 1);
  return true;
}

constexpr const char* kUsage =
    "usage: design_bench [--dir DIR] [--every N] [--seed S] [--repeat R] [--scores]\n"
    "  one episode of every N-th design (.fsm, .genome) of DIR on seed S, R times each;\n"
    "  prints each design's CPU (and with --scores its score) and the medians by method\n";

int Usage(const char* why) {
  std::fprintf(stderr, "design_bench: %s\n%s", why, kUsage);
  return 2;
}

bool ParsePositive(const char* text, long& out) {
  const char* end = text + std::char_traits<char>::length(text);
  const auto [ptr, ec] = std::from_chars(text, end, out);
  return ec == std::errc() && ptr == end && out > 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = SHEPHERD_DESIGNS_DIR;
  long every = 1, seed = 1, repeat = 1;
  bool scores = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg == "--scores") {
      scores = true;
    } else if (arg == "--dir" && has_value) {
      dir = argv[++i];
    } else if ((arg == "--every" || arg == "--seed" || arg == "--repeat") && has_value) {
      long& target = arg == "--every" ? every : arg == "--seed" ? seed : repeat;
      if (!ParsePositive(argv[++i], target)) {
        return Usage((arg + " needs a positive integer, got '" + argv[i] + "'").c_str());
      }
    } else {
      return Usage(("unknown or incomplete argument '" + arg + "'").c_str());
    }
  }

  std::error_code error;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".fsm" || ext == ".genome") files.push_back(entry.path());
  }
  if (error) return Usage(("cannot list " + dir + ": " + error.message()).c_str());
  std::sort(files.begin(), files.end());
  std::vector<Design> designs;
  for (std::size_t i = 0; i < files.size(); i += static_cast<std::size_t>(every)) {
    Design d;
    d.file = files[i].filename().string();
    if (!SplitName(d.file, d.method, d.scenario)) {
      return Usage(("not METHOD-SCENARIO-RUN: " + d.file).c_str());
    }
    std::ifstream in(files[i]);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) return Usage(("cannot read " + files[i].string()).c_str());
    d.text = text.str();
    designs.push_back(std::move(d));
  }
  if (designs.empty()) return Usage(("no .fsm or .genome file in " + dir).c_str());

  std::map<std::string, std::vector<double>> cpu_by_method, wall_by_method;
  std::vector<double> designed_cpu, designed_wall;
  for (const Design& d : designs) {
    auto scenario = shepherd::ParseScenario(d.scenario);
    if (!scenario.ok()) return Usage((d.file + ": " + std::string(scenario.status().message())).c_str());
    shepherd::eval::EvaluationRequest request;
    request.controller = d.text;
    request.scenario = *scenario;
    request.seed = static_cast<std::uint64_t>(seed);
    double best_cpu = 1e300, best_wall = 1e300, score = 0.0;
    for (long r = 0; r < repeat; ++r) {
      const double cpu0 = ThreadCpuSeconds();
      const auto wall0 = std::chrono::steady_clock::now();
      auto outcome = shepherd::eval::Evaluate(request);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const double cpu = ThreadCpuSeconds() - cpu0;
      if (!outcome.ok()) {
        std::fprintf(stderr, "design_bench: %s: %s\n", d.file.c_str(),
                     std::string(outcome.status().message()).c_str());
        return 1;
      }
      best_cpu = std::min(best_cpu, cpu);
      best_wall = std::min(best_wall, wall);
      score = outcome->score;
    }
    cpu_by_method[d.method].push_back(1e3 * best_cpu);
    wall_by_method[d.method].push_back(1e3 * best_wall);
    if (d.method != "rwalk") {
      designed_cpu.push_back(1e3 * best_cpu);
      designed_wall.push_back(1e3 * best_wall);
    }
    if (scores) {
      std::printf("%s\t%.3f ms CPU\t%.17g\n", d.file.c_str(), 1e3 * best_cpu, score);
    } else {
      std::printf("%s\t%.3f ms CPU\n", d.file.c_str(), 1e3 * best_cpu);
    }
  }
  for (const auto& [method, cpu] : cpu_by_method) {
    std::printf("method %s designs %zu median_cpu_ms %.3f median_wall_ms %.3f\n", method.c_str(),
                cpu.size(), Median(cpu), Median(wall_by_method[method]));
  }
  std::printf("designed designs %zu median_cpu_ms %.3f median_wall_ms %.3f\n", designed_cpu.size(),
              Median(designed_cpu), Median(designed_wall));
  return 0;
}
