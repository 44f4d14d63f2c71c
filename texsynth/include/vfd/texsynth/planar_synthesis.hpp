#pragma once
// Planar texture synthesis oriented by a field (paper §7.3, on the plane).
//
// Coarse to fine over Gaussian pyramids of the exemplar and the output, the
// output is a map of exemplar coordinates (Ashikhmin 2001; Lefebvre and Hoppe
// 2005). Each level is upsampled from the coarser one (a child inherits its
// parent's coordinate, doubled and offset along the field's frame), then
// corrected in passes: every pixel compares its K x K neighbourhood, sampled
// in the frame of the field at that pixel (offset d in the exemplar is read
// at p + R(theta) d in the output, bilinearly), with exemplar neighbourhoods
// and takes the best. The exemplar's x axis follows the field; with a
// texture scale s the offsets are s R(theta) d, so features grow s times.
//
// Search: the fast mode tries the coherent candidates of the 3 x 3 neighbours
// (the coordinate a neighbour's source implies for this pixel) with their
// k-coherence sets, the nearest exemplar neighbourhood from a kd-tree over
// PCA-reduced neighbourhoods, the current coordinate and a few random ones;
// --exact tries every exemplar coordinate.
//
// Determinism: each correction pass runs in four sub-passes (the pixels of
// one 2 x 2 parity class each), reading the state at the sub-pass start and
// random numbers from a hash of (seed, level, pass, pixel), so the result
// does not depend on the number of threads.
#include <cstdint>
#include <vector>

#include "vfd/core/field/field_grid.hpp"
#include "vfd/images/image.hpp"
#include "vfd/texsynth/synthesis_options.hpp"

namespace vfd::texsynth {

struct PlanarSynthesisOptions : SynthesisOptions {
  /// Pyramid levels (0 = as many as keep the coarsest exemplar at least
  /// 4 * neighborhood pixels on its short side, at most 5).
  int levels = 0;
  /// Texture scale per output pixel (row-major, field.width * field.height,
  /// positive; texture_scale.hpp): features are `scale` times their size in
  /// the exemplar there (offset d of the exemplar is read at
  /// p + scale R(theta) d). Empty: 1 everywhere.
  std::vector<float> scale;
};

/// Exemplar coordinate of an output pixel (integer pixel of the exemplar).
struct ExemplarCoord {
  std::int32_t x = 0, y = 0;
  bool operator==(const ExemplarCoord&) const = default;
};

struct PlanarSynthesis {
  /// width x height, the exemplar's channels and encoding: pixel p is exactly
  /// the exemplar's pixel coords[p].
  Image image;
  /// Row-major, width * height.
  std::vector<ExemplarCoord> coords;
  /// Mean over output pixels of the squared difference per sample between the
  /// pixel's oriented neighbourhood and the exemplar's at its coordinate, at
  /// the finest level after the last pass (samples in [0, 1]).
  double mean_error = 0;
  int levels = 0;
};

/// Synthesises a field.width x field.height image from the exemplar; the
/// field gives the direction at each output pixel (zero or invalid samples
/// keep the exemplar's orientation). Throws InvalidInputError for an
/// exemplar smaller than 2 * neighborhood on a side, no channels, or bad
/// options (a scale of the wrong size or not positive).
PlanarSynthesis synthesizePlanar(const Image& exemplar, const FieldGrid& field,
                                 const PlanarSynthesisOptions& options = {});

/// Carries another map of the same exemplar (same width and height, any
/// channels) through a synthesis' coordinates. Throws InvalidInputError when
/// the map's size differs from the exemplar's.
Image transferMap(const Image& map, const std::vector<ExemplarCoord>& coords, int width, int height,
                  int exemplar_width, int exemplar_height);

}  // namespace vfd::texsynth
