#pragma once
// Texture synthesis on a surface oriented by the designed field (paper §7.3,
// Fig. 2 and 22; Turk 2001, Wei and Levoy 2001).
//
// The points are the vertices of a hierarchy of nested meshes (repeated
// midpoint subdivision of the domain mesh, surface_hierarchy.hpp), levels
// about 4x apart, matched coarse to fine with a Gaussian pyramid of the
// exemplar: one vertex spacing of level l is one pixel of exemplar level l.
// Every point holds an exemplar coordinate (its colour is the exemplar's
// there). A point's neighbourhood is a K x K grid of samples laid out in its
// tangent plane along the field (the exemplar's +x) and its perpendicular
// (the exemplar's +y is the clockwise perpendicular seen from outside),
// placed on the surface by straight walks (tangent_walk.hpp) and read from
// the colours synthesised so far by barycentric interpolation; below the
// coarsest level it also holds R x R samples (R = 2 * ((K / 2 + 1) / 2) + 1,
// 5 for K = 7) of the coarser level's colours (upsampled by the subdivision
// stencil) at twice the spacing: with 3 x 3 the coarse structure was too weak
// to keep a 7 x 7 window off constant patches of wide stripes.
//
// Per level: a sweep along the field (Turk): points ordered by a scalar that
// grows along the field and visited in bands one spacing wide, each reading
// only what earlier bands synthesised (samples that land on points not yet
// visited are unknown and left out of the comparison, as in Wei and Levoy's
// causal neighbourhoods); then full-neighbourhood refinement passes (Wei and
// Levoy). Each point takes the exemplar coordinate whose neighbourhood is
// nearest (sum of squared differences over the known samples).
//
// Search: on the coarsest level every exemplar coordinate (the exemplar is
// small there). Finer levels: the coherent candidates of the 1-ring (the
// coordinate each neighbour's source implies for this point) with their
// k-coherence sets (Tong et al. 2002), the nearest exemplar neighbourhood in a
// kd-tree over PCA-reduced neighbourhoods (once the whole neighbourhood is
// known), the point's current coordinate and a few random ones; `exact` tries
// every coordinate.
//
// Determinism: a band or pass reads the state at its start, random numbers are
// hashes of (seed, level, pass, point), so the result does not depend on the
// number of threads.
#include <cstdint>
#include <memory>
#include <vector>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/mesh/mesh.hpp"
#include "vfd/images/image.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/synthesis_options.hpp"

namespace vfd::texsynth {

struct SurfaceSynthesisOptions : SynthesisOptions {
  /// Levels of the point hierarchy and of the exemplar pyramid (1 to 6).
  int levels = 3;
  /// Points wanted on the finest level (surface_hierarchy.hpp).
  int points = 100000;
  /// Texture scale per vertex of field.mesh() (texture_scale.hpp), carried to
  /// every level: a point's samples are scale * spacing apart, so features
  /// grow `scale` times. Empty: 1 everywhere.
  std::vector<double> scale;
};

struct SurfaceSynthesis {
  /// The finest level's mesh (the domain mesh subdivided).
  std::shared_ptr<const Mesh> mesh;
  /// Per vertex of `mesh`: its exemplar coordinate.
  std::vector<ExemplarCoord> coords;
  /// Per vertex: the exemplar's pixel at coords (channels values each, the
  /// exemplar's encoding).
  std::vector<float> colors;
  int channels = 0;
  /// Per vertex: the field's fan-frame angle (tangent_walk.hpp).
  std::vector<double> angle;
  /// Mean over the finest points of the squared difference per sample between
  /// the point's full neighbourhood and the exemplar's at its coordinate
  /// (samples in [0, 1]).
  double mean_error = 0;
  /// Levels used and their vertex counts, coarsest first.
  int levels = 0;
  std::vector<int> level_vertices;
};

/// Synthesises the exemplar over field.mesh(). Throws InvalidInputError for an
/// exemplar with no channels or too small for the neighbourhood on the
/// coarsest level (2K + 2 pixels a side), or bad options (a scale that is
/// not one positive value per vertex).
SurfaceSynthesis synthesizeSurface(const Image& exemplar, const VectorField& field,
                                   const SurfaceSynthesisOptions& options = {});

}  // namespace vfd::texsynth
