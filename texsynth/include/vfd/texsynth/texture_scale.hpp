#pragma once
// The texture scale the design's elements set (paper §7.3: the field gives
// the synthesis "local orientation and scale"; issue 13, item 1).
//
// Every element carries a magnitude: a regular element the length of its
// vector, a singular one its strength k times sqrt(scale.x * scale.y) (the
// square root of |det| of its matrix: how fast its field grows per unit of
// distance). The element scale at a point is the mean of those magnitudes
// weighted by the elements' own decay weights exp(-d rho^2) there (rho
// Euclidean on planes and images, geodesic on meshes: the weights of the
// field's sum, formed relative to the largest so they never underflow),
// divided by the geometric mean of the magnitudes and clamped to
// [min_scale, max_scale]. Texture scale 1 is the exemplar's own (one exemplar
// pixel per output pixel, or per finest point spacing on a mesh), 2 makes
// every feature twice as large. A design whose elements all have the same
// magnitude gets 1 everywhere; two elements of magnitudes 1 and 2 give
// 1/sqrt(2) and sqrt(2) where each dominates.
//
// Why not the field's magnitude |v| itself: it goes to zero at every singular
// element (linearly in the distance) and decays as exp(-d rho^2) away from
// every element (with the default decay 16 / D^2 a lone regular element's
// field at half the diagonal is e^-4 = 1.8 % of its value at the element), so
// the texture would shrink to the clamp around every singularity and far
// from every element. Edits (rotate, smooth, cancel, move) change the field's
// directions, not this scale.
#include <vector>

#include "vfd/core/document/design.hpp"
#include "vfd/core/document/design_field.hpp"

namespace vfd::texsynth {

struct TextureScaleOptions {
  /// The clamp of the texture scale: below 1/2 a K x K neighbourhood spans
  /// too few output pixels to tell features apart (and the exemplar aliases),
  /// above 2 the output copies each exemplar pixel into a visible block.
  double min_scale = 0.5;
  double max_scale = 2.0;
  /// Worker threads (0 = all); the result does not depend on it.
  int threads = 0;
};

/// Plane and image domains: the scale at the centres of a width x height
/// grid of pixels spanning the domain (pixel (i, j) at ((i + 0.5) W / width,
/// (j + 0.5) H / height) in document pixels, as sampleFieldGrid), row-major.
/// `designed` is buildDesignField's result (its basis fields). A design
/// without elements gives 1 everywhere. Throws InvalidInputError for a
/// non-positive size or a clamp with min_scale <= 0 or min_scale > max_scale.
std::vector<float> planarElementScale(const DesignedField& designed, int width, int height,
                                      const TextureScaleOptions& options = {});

/// Mesh domains: the scale at every vertex of designed.mesh (the domain mesh
/// the field lives on), each element snapped to its nearest surface point as
/// the field's builder does and rho its fast-marching distance from there
/// (vertices no element reaches get 1). Throws InvalidInputError as
/// planarElementScale and for a design that is not on a mesh.
std::vector<double> meshElementScale(const Design& design, const DesignedField& designed,
                                     const TextureScaleOptions& options = {});

}  // namespace vfd::texsynth
