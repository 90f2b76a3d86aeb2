// Iterated F-race's sampling models over a ParameterSpace, as irace 3.5 keeps them.
//
// A model belongs to one elite configuration and holds, for every free parameter (in the
// space's order; fixed parameters have an empty entry):
//   categorical: the probability of each value;
//   integer/real: {standard deviation, last known value (NaN if none)}; the deviation is in the
//                 parameter's units, or in [0, 1] units for log-scale and dependent domains;
//   ordinal:     {standard deviation over value indexes}.
// Pure functions of their arguments and of the Rng passed in; thread-compatible.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "shepherd/irace/forbidden.h"
#include "shepherd/irace/parameter_space.h"
#include "shepherd/common/rng.h"

namespace shepherd::engine {

using ParameterModel = std::vector<double>;
using Model = std::vector<ParameterModel>;  // one entry per parameter of the space

// A sample of X ~ N(mean, sd) conditioned on lower <= X <= upper (Robert's 1995 algorithm:
// normal, exponential or uniform rejection depending on where the interval lies).
double TruncatedNormal(Rng& rng, double mean, double sd, double lower, double upper);

// A configuration drawn uniformly (irace's sampleUniform): conditions respected, integers
// uniform on their range, reals rounded to their digits, log scales uniform in the logarithm.
Configuration SampleUniform(const ParameterSpace& space, Rng& rng);

// A configuration drawn about `parent` with the parent's `model` (irace's sampleModel).
Configuration SampleAround(const ParameterSpace& space, const Configuration& parent,
                           const Model& model, Rng& rng);

// How many configurations in a row may be forbidden before sampling gives up (irace 3.5).
inline constexpr int kForbiddenDraws = 100;

// SampleUniform again while `forbidden` forbids the draw, at most kForbiddenDraws draws
// (irace's sampleUniform); nullopt when every draw was forbidden. Nothing forbidden: one draw.
std::optional<Configuration> SampleUniformAllowed(const ParameterSpace& space,
                                                  const ForbiddenConfigurations& forbidden, Rng& rng);

// An elite of the last race and its model (both owned by the caller).
struct EliteModel {
  const Configuration* config = nullptr;
  const Model* model = nullptr;
};

// One new configuration about the elites (best first; irace's sampleModel): a parent drawn with
// weights decreasing linearly with its rank, then SampleAround with its model; both drawn again
// while `forbidden` forbids the configuration, at most kForbiddenDraws times. Returns the
// parent's position in `elites` and the configuration; nullopt when every draw was forbidden.
std::optional<std::pair<int, Configuration>> SampleAroundElites(
    const ParameterSpace& space, const std::vector<EliteModel>& elites,
    const ForbiddenConfigurations& forbidden, Rng& rng);

// The model irace gives an elite of the first race: uniform probabilities, deviations of half
// the range (0.5 for log / dependent domains), ordinal (n - 1) / 2.
Model InitialModel(const ParameterSpace& space, const Configuration& elite);

// The model of an elite for iteration `iteration` (1-based) of `iterations`, from `base` (the
// elite's own model if it had one, else its parent's; `own` says which): categorical
// probabilities move toward the elite's value by (iteration - 1) / iterations, then (elitist
// irace) are capped at 0.2^(1/N_param) and renormalized; deviations shrink by
// (1 / new_configurations)^(1/N_param).
Model UpdateModel(const ParameterSpace& space, const Configuration& elite, Model base, bool own,
                  int iteration, int iterations, int new_configurations);

// Soft restart of a model (irace's restartConfigurations): probabilities p -> 0.9 p + 0.1 max p
// renormalized; deviations -> min(sd * n^(2/N_param), initial sd * (1/n)^(1/N_param)).
Model RestartModel(const ParameterSpace& space, Model model, int new_configurations);

// Indexes of the configurations that are similar to another in the list (irace's
// similarConfigurations): equal categorical/ordinal values and every numeric value within
// `threshold` of the range (both inactive counts as equal).
std::vector<int> SimilarConfigurations(const ParameterSpace& space,
                                       const std::vector<Configuration>& configurations,
                                       double threshold);
// The same over configurations the caller keeps (none null), without copying them.
std::vector<int> SimilarConfigurations(const ParameterSpace& space,
                                       const std::vector<const Configuration*>& configurations,
                                       double threshold);

}  // namespace shepherd::engine
