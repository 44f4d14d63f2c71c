#pragma once
// Paper grain: a generated tooth texture (isotropic value noise in three
// octaves, so it favours no stroke direction), deterministic for a seed. It
// decides how much graphite a pixel takes, not the paper's colour: blank
// paper stays exactly the paper colour.
#include <cstdint>
#include <vector>

#include "vfd/render/rasterizer.hpp"

namespace vfd {

struct PaperGrainOptions {
  /// Size of the coarsest octave's cells in pixels.
  double scale = 6.0;
  std::uint32_t seed = 1;
  /// Worker threads (0 = all cores); the grain does not depend on it.
  int threads = 1;
};

/// Grain heights in [0, 1], width x height row-major (mean about 0.5).
std::vector<float> paperGrain(int width, int height, const PaperGrainOptions& options = {});

/// The same grain on the covered pixels of `g` only (where graphite can land),
/// 0 elsewhere: each covered pixel has the value paperGrain gives it.
std::vector<float> paperGrain(const GBuffer& g, const PaperGrainOptions& options = {});

}  // namespace vfd
