// synthetic_target: a noisy synthetic tuning problem with irace 3.x's target-runner calling
// convention, used to compare `shepherd tune` with irace 3.5 on equal terms (docs/engines.md).
//
//   synthetic_target CONFIG_ID INSTANCE_ID SEED INSTANCE --name value ...
//       prints the noisy cost of the configuration on INSTANCE ("PROBLEM/K") with SEED.
//   synthetic_target --quality PROBLEM --name value ...
//       prints the noise-free, instance-free quality (what the comparison reports).
//
// Problems (parameters files in bench/synthetic/PROBLEM/parameters.txt):
//   sphere3: 3 reals; mixed8: 8 parameters of every type, 4 conditional;
//   cond20: 20 parameters, 3 conditional. Each optimum has quality 0.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "shepherd/common/fnv1a.h"
#include "shepherd/common/rng.h"
#include "shepherd/common/seeds.h"

namespace {

using Values = std::map<std::string, std::string>;

double Num(const Values& v, const std::string& name, double missing = 0.0) {
  auto it = v.find(name);
  return it == v.end() ? missing : std::strtod(it->second.c_str(), nullptr);
}
std::string Str(const Values& v, const std::string& name) {
  auto it = v.find(name);
  return it == v.end() ? "" : it->second;
}
double Sq(double x) { return x * x; }

double Sphere3(const Values& v) {
  return Sq(Num(v, "x") - 1.0) + Sq(Num(v, "y") + 2.0) + Sq(Num(v, "z") - 0.5);
}

double Mixed8(const Values& v) {
  const std::string algo = Str(v, "algo");
  double f;
  if (algo == "sa") {
    f = 1.0 + Sq(std::log10(Num(v, "temp", 1.0)) - 0.5);
  } else if (algo == "ga") {
    f = Sq((Num(v, "pop") - 200.0) / 100.0) + 4.0 * Sq(Num(v, "mut") - 0.1);
  } else {
    f = 0.5 + Sq((Num(v, "tabu") - 7.0) / 5.0);
  }
  const std::string ls = Str(v, "ls");
  f += ls == "none" ? 1.0 : (ls == "first" ? 0.3 : 0.0);
  f += 0.5 * Sq(std::log10(Num(v, "iters", 1.0)) - 2.5);
  const std::string level = Str(v, "level");
  f += level == "low" ? 0.5 : (level == "high" ? 0.2 : 0.0);
  return f;
}

double Cond20(const Values& v) {
  double f = 0.0;
  for (int i = 1; i <= 12; ++i) {
    const double target = 0.1 + 0.8 * (i % 5) / 4.0;
    f += (1.0 + 0.25 * i) * Sq(Num(v, "r" + std::to_string(i)) - target);
  }
  for (int j = 1; j <= 3; ++j) f += Sq((Num(v, "n" + std::to_string(j)) - 4.0 * j) / 5.0);
  const std::string mode = Str(v, "mode");
  if (mode == "m1") {
    f += 0.5 + 2.0 * Sq(Num(v, "g1") - 0.3);
  } else if (mode == "m2") {
    f += 3.0 * Sq(Num(v, "g2") + 0.5);
  } else {
    f += 1.0;
  }
  f += Str(v, "kernel") == "k1" ? 0.4 : 0.1 * Sq(Num(v, "g3") - 6.0) / 4.0;
  return f;
}

bool Quality(const std::string& problem, const Values& v, double* out) {
  if (problem == "sphere3") {
    *out = Sphere3(v);
  } else if (problem == "mixed8") {
    *out = Mixed8(v);
  } else if (problem == "cond20") {
    *out = Cond20(v);
  } else {
    return false;
  }
  return true;
}

Values ParseSwitches(int argc, char** argv, int first) {
  Values v;
  for (int i = first; i + 1 < argc; i += 2) {
    std::string name = argv[i];
    while (!name.empty() && name[0] == '-') name.erase(0, 1);
    v[name] = argv[i + 1];
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "--quality") {
    double q;
    if (!Quality(argv[2], ParseSwitches(argc, argv, 3), &q)) {
      std::fprintf(stderr, "synthetic_target: unknown problem '%s'\n", argv[2]);
      return 1;
    }
    std::printf("%.10g\n", q);
    return 0;
  }
  if (argc < 5) {
    std::fprintf(stderr, "usage: synthetic_target CONFIG_ID INSTANCE_ID SEED PROBLEM/K switches...\n");
    return 1;
  }
  const std::string instance = argv[4];
  const auto slash = instance.find('/');
  const std::string problem = instance.substr(0, slash);
  const int k = slash == std::string::npos ? 0 : std::atoi(instance.c_str() + slash + 1);
  const std::uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  double q;
  if (!Quality(problem, ParseSwitches(argc, argv, 5), &q)) {
    std::fprintf(stderr, "synthetic_target: unknown problem in instance '%s'\n", argv[4]);
    return 1;
  }
  // Instances scale the landscape and add an offset (so that ranks, not raw costs, matter).
  // The noise has a part shared by every configuration run with one seed (runs of a real
  // stochastic algorithm with one seed are correlated) and a part of the configuration's own
  // that grows with its cost, so that ranks on one instance are noisy and racing matters.
  std::string text;
  for (int i = 5; i < argc; ++i) text += std::string(argv[i]) + " ";
  const std::uint64_t hash = shepherd::Fnv1a(text);  // of the switches
  shepherd::Rng shared(shepherd::DeriveSeed(seed, "synthetic", static_cast<std::uint64_t>(k)));
  shepherd::Rng own(shepherd::DeriveSeed(seed, "configuration", hash));
  const double cost = q * (1.0 + 0.2 * k) + k + shared.Normal(0.0, 1.0) + own.Normal(0.0, 0.5 + 0.2 * q);
  std::printf("%.10g\n", cost);
  return 0;
}
