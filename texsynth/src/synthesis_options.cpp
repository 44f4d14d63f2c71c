#include "vfd/texsynth/synthesis_options.hpp"

#include <string>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::texsynth {

void checkSynthesisOptions(const SynthesisOptions& o, int min_passes, int channels) {
  const auto range = [](const char* name, int v, int lo, int hi) {
    if (v < lo || v > hi)
      throw InvalidInputError(std::string(name) + " must be " + std::to_string(lo) + " to " +
                              std::to_string(hi) + " (got " + std::to_string(v) + ")");
  };
  const int K = o.neighborhood;
  if (K < 3 || K > 15 || K % 2 == 0)
    throw InvalidInputError("--neighborhood must be odd, 3 to 15 (got " + std::to_string(K) + ")");
  range("--passes", o.passes, min_passes, 16);
  range("--coherence-set", o.coherence_set, 0, 32);
  range("PCA dimensions", o.pca_dimensions, 1, 64);
  range("random candidates", o.random_candidates, 0, 64);
  if (channels < 1 || channels > 4)
    throw InvalidInputError("exemplar has " + std::to_string(channels) +
                            " channels (1 to 4 are supported)");
}

}  // namespace vfd::texsynth
