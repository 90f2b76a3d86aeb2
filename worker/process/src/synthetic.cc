#include "shepherd/worker/synthetic.h"

#include <cstdio>
#include <string>

#include "shepherd/common/fnv1a.h"
#include "shepherd/common/rng.h"

namespace shepherd::worker {
namespace {

double UnitFromBits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

SyntheticCost::SyntheticCost(std::string_view controller, std::string_view instance)
    : text_hash_(Fnv1a(instance, Fnv1a(controller, kFnvShortBasis))) {
  double x = 0, y = 0, z = 0;
  char tail = 0;
  std::string text(controller);
  if (std::sscanf(text.c_str(), "synthetic %lf %lf %lf%c", &x, &y, &z, &tail) == 3) {
    base_ = (x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6) + (z - 0.5) * (z - 0.5);
  } else {
    base_ = UnitFromBits(MixBits(text_hash_));
  }
}

eval::EvaluationOutcome SyntheticCost::At(std::uint64_t seed) const {
  const double noise = 0.05 * (UnitFromBits(MixBits(seed ^ text_hash_)) - 0.5);
  eval::EvaluationOutcome out;
  out.cost = base_ + noise;
  out.score = -out.cost;
  return out;
}

eval::EvaluationOutcome SyntheticEvaluate(std::string_view controller, std::string_view instance,
                                          std::uint64_t seed) {
  return SyntheticCost(controller, instance).At(seed);
}

}  // namespace shepherd::worker
