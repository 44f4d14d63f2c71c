#pragma once
// The per-pixel weight of the designed field in `--direction blend`:
//
//   w(p) = max over the design's elements e of exp(-d_e * |p - p_e|^2)
//
// with d_e the element's own decay, else the document's decay, else the
// default 16 / D^2 (D = the domain's diagonal), i.e. the same Gaussian falloff
// with which each element contributes to the designed field (docs/design.md §4).
// w = 1 at an element and falls to 1/e where its influence does; strokes follow
// the designed field where the user placed elements and the photo's gradient
// normal far from them. A design without elements gives w = 0 everywhere.
#include <vector>

#include "vfd/core/document/design.hpp"

namespace vfd::painterly {

/// Row-major width*height weights in [0, 1], sampled at pixel centres.
/// Element positions are the design's document coordinates, which must
/// already be the photo's pixels (see fitDesignToPhoto).
std::vector<float> elementWeight(const Design& design, int width, int height);

}  // namespace vfd::painterly
