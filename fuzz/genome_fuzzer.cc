// libFuzzer harness of the EvoCMY genome parser (worker/control/evocmy.h).
// Checks: no crash or sanitizer report; a rejection is InvalidArgument; an accepted genome is
// valid (192 finite weights in [-5, 5]), prints to text that parses back bit for bit and prints
// the same again, and the network gives finite outputs in [0, 1] for a fixed input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "shepherd/control/evocmy.h"

namespace sc = shepherd::control;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto genome = sc::ParseGenome(text);
  if (!genome.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(genome.status()), "%s",
               genome.status().ToString().c_str());
    return 0;
  }
  FUZZ_CHECK(sc::ValidateGenome(*genome).ok(), "accepted an invalid genome: %s",
             sc::ValidateGenome(*genome).ToString().c_str());
  const std::string printed = sc::PrintGenome(*genome);
  auto again = sc::ParseGenome(printed);
  FUZZ_CHECK(again.ok(), "printed genome rejected: %s", again.status().ToString().c_str());
  FUZZ_CHECK(again->size() == genome->size(), "size changed");
  for (std::size_t i = 0; i < genome->size(); ++i) {
    // Bit for bit (so -0 stays -0).
    FUZZ_CHECK(std::memcmp(&(*again)[i], &(*genome)[i], sizeof(double)) == 0,
               "weight %zu: %.17g reads back as %.17g", i, (*genome)[i], (*again)[i]);
  }
  FUZZ_CHECK(sc::PrintGenome(*again) == printed, "prints differently the second time");
  sc::EvoCmyInputVector x;
  for (int i = 0; i < sc::kEvoInputs; ++i) x[i] = (i % 3) * 0.5;
  x[sc::kEvoBiasInput] = 1.0;
  for (double o : sc::EvoCmyOutputs(*genome, x)) {
    FUZZ_CHECK(std::isfinite(o) && o >= 0.0 && o <= 1.0, "output %.17g", o);
  }
  return 0;
}
