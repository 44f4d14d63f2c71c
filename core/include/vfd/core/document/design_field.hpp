#pragma once
// Building the initial field of a design document (paper §4.1): the domain
// mesh, then the sum of the elements' basis fields sampled at its vertices.
//
// One builder per domain kind:
//   plane  makePlaneGrid(size, planeCells(size, resolution)), positions in
//          document pixels (x right, y down), frame e1 = +x, e2 = -y;
//   image  the same with the photo's size (DesignFieldOptions::image_size: the
//          caller reads it, so the core needs no image I/O);
//   mesh   the domain's mesh file (loadMesh) after `subdivide` levels of the
//          paper's 4-fold subdivision; each element snapped to the nearest
//          surface point, a regular element's vector projected onto the
//          tangent plane there, and the surface basis fields (geodesic polar
//          map, decay in geodesic distance, transport) summed at the vertices
//          (surface_basis.hpp).
// Method smoothest (every kind): the same elements, in the tangent frames of
// the faces they lie in, are given to SmoothestDesigner instead of summed.
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "vfd/core/document/design.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/geodesics/polar_map.hpp"

namespace vfd {

class DesignFieldCache;

struct DesignFieldOptions {
  /// Image domains: returns the photo's size (width, height) in pixels for
  /// the resolved path. Required for image domains; may throw IoError.
  std::function<Vec2(const std::filesystem::path&)> image_size;
  /// Worker threads for sampling the elements (0 = all hardware threads).
  int threads = 0;
  /// Mesh domains: how the geodesic polar maps are computed (method, disk
  /// share, seed of the random angles where tracing fails).
  PolarMapOptions polar_map;
  /// Optional: the polar maps and the smoothest factorisation of earlier
  /// builds on the same mesh, reused and updated (design_field_cache.hpp);
  /// the field is the same as without it. Null: nothing kept.
  DesignFieldCache* cache = nullptr;
};

struct DesignedField {
  std::shared_ptr<const Mesh> mesh;
  VectorField field;
  /// Decay used for elements without their own (the document's, or 16 / D^2).
  double decay = 0.0;
  /// Plane/image: size of the domain in document pixels (width, height).
  Vec2 size = Vec2::Zero();
  /// Plane/image: the frame that maps document coordinates to the frame
  /// coordinates the basis fields live in (toLocal of (x, y, 0)).
  Frame frame;
  /// Plane/image: the elements resolved into frame coordinates, in document
  /// order (editing code can re-evaluate them anywhere). The field is their
  /// sum only for method paper.
  std::vector<BasisField> basis;
  /// Method smoothest: the elements (document order) whose blend into the
  /// smooth field was dropped (the two fields were pi/2 or more apart on a
  /// blend ring: only the hard 1-ring carries the element's own field), and
  /// the largest angle between an element's field and the smooth one on the
  /// blend rings that were kept (radians).
  std::vector<int> blend_dropped;
  double max_blend_angle = 0.0;
};

/// The default decay 16 / D^2 (D = domain bounding-box diagonal): influence
/// 1/e at a quarter of the diagonal.
double defaultDecay(double diagonal);

/// Builds the domain and samples the design's elements at its vertices.
/// Throws InvalidInputError (message names the JSON path and value) for an
/// element outside the domain, a zero or non-finite regular vector, a
/// non-positive or non-finite strength, scale or decay, a non-finite rotation,
/// a non-positive domain size or resolution, an image domain without
/// options.image_size. IoError from image_size and from loading a mesh passes
/// through.
DesignedField buildDesignField(const Design& design, const DesignFieldOptions& options = {});

/// Plane/image builder on a given domain mesh (a z = 0 mesh with normal -z,
/// e.g. from makePlaneGrid): validates the elements against the rectangle
/// [0, size.x] x [0, size.y] and samples them at the mesh's vertices. Lets a
/// caller reuse one mesh for many designs. Throws as buildDesignField.
DesignedField buildPlanarDesignField(const Design& design, std::shared_ptr<const Mesh> mesh,
                                     const Vec2& size, const DesignFieldOptions& options = {});

/// Mesh domains: loads design.resolvedPath() and applies domain.subdivide
/// levels of 4-fold subdivision. Throws IoError / InvalidInputError from
/// loadMesh, InvalidInputError for a negative subdivide.
std::shared_ptr<const Mesh> loadDomainMesh(const Design& design);

/// Mesh builder on a given (already subdivided) mesh: snaps the elements to
/// the surface and sums their surface basis fields. Throws InvalidInputError
/// (message names the JSON path) for a non-finite position, a regular vector
/// that is zero or normal to the surface, a non-positive strength, scale or
/// decay, a non-finite rotation.
DesignedField buildMeshDesignField(const Design& design, std::shared_ptr<const Mesh> mesh,
                                   const DesignFieldOptions& options = {});

/// Resolves a document element into frame coordinates.
///   center: the element position in frame coordinates;
///   vector: a regular element's vector in frame coordinates (ignored otherwise);
///   decay:  the decay constant to use (the element's, or the document default).
BasisField makeBasisField(const Element& element, const Vec2& center, const Vec2& vector,
                          double decay);

/// Samples basis fields (frame coordinates of `frame`) at the vertices of
/// mesh into vertex-frame values.
VectorField sampleBasisFields(std::shared_ptr<const Mesh> mesh, const Frame& frame,
                              const std::vector<BasisField>& basis, int threads = 0);

}  // namespace vfd
