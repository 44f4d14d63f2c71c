#pragma once
// Which singularities of a designed field the design asked for (issue #14):
// each singularity is `designed` when it lies within a stated radius of an
// element whose basis field puts a singularity of the same Poincaré index
// there (source, sink and centers +1, saddle -1; regular elements design
// none), else `extra`; plus the least number of extra singularities the
// domain's topology forces.
//
// Matching is one-to-one and greedy: of all (element, singularity) pairs of
// matching index within the radius, the nearest pair first, each element
// and each singularity at most once. Distances are Euclidean (document
// pixels on planes and images, mesh units on meshes): at these radii within
// a few per cent of geodesic on the bundled meshes.
//
// The paper's superposition moves the zeros of the elements' basis fields
// (each field is perturbed by its neighbours', §4.1) by a distance that
// follows the decay length, so the default radius grows with it; a strong
// anisotropic element next to another can still have its singularity farther
// away, which is then honestly an extra (state a radius to say otherwise).
//
// Forced extras: on a closed surface the indices sum to the Euler
// characteristic chi (Poincaré-Hopf) and every face index of a piecewise
// linear field is -1, 0 or +1, so at least |chi - sum of the designed
// indices| singularities are extra. A domain with boundary (planes, images,
// meshes with boundary loops) forces none: the boundary absorbs any index.
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/document/design.hpp"
#include "vfd/core/document/report.hpp"
#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

/// Where an element expects its singularity: its position on the domain
/// (document point on planes, the snapped surface point on meshes) and the
/// Poincaré index its basis field has there (0: regular, designs nothing).
struct PlacedElement {
  Vec3 position = Vec3::Zero();
  int index = 0;
  /// Index into Design::elements.
  int element = -1;
};

/// The elements of `design` on `mesh` (the domain mesh the field lives on).
std::vector<PlacedElement> placeElements(const Design& design, const Mesh& mesh);

/// The same, with the elements' surface points already known (snapped: one
/// per element, e.g. DesignedField::element_points): exactly the result of
/// placeElements(design, mesh) without snapping again. Throws
/// InvalidInputError when the counts differ.
std::vector<PlacedElement> placeElements(const Design& design, const Mesh& mesh,
                                         const std::vector<SurfacePoint>& snapped);

/// The default radius within which a singularity counts as designed:
/// max(3 mean edge lengths, 0.03 D, 0.3 / sqrt(decay)) for the domain's
/// bounding-box diagonal D and the document's decay (0: the last term is
/// left out). The last term follows the superposition: with the default
/// decay 16 / D^2 a source and a sink 210 px apart on a 512^2 plane have
/// their zeros 40 px outside the elements (measured), and 0.3 / sqrt(decay)
/// = 0.075 D = 54 px there.
double defaultDesignedRadius(const Mesh& mesh, double decay);

/// Follows the successful edits of `records` (one per design.edits entry):
/// a `move` whose named position lies within `radius` of an element's
/// expected position carries the nearest such element (of index +-1) to the
/// target; a `cancel` removes the elements within `radius` of each named
/// position and of the partner chosen. Other edits change no expectation.
std::vector<PlacedElement> followEdits(std::vector<PlacedElement> placed, const Design& design,
                                       const std::vector<EditRecord>& records, const Mesh& mesh,
                                       double radius);

struct RoleOptions {
  /// Radius for `designed` (document units); 0 = defaultDesignedRadius with
  /// `decay`.
  double designed_radius = 0.0;
  /// The document's decay (DesignedField::decay); 0 = none.
  double decay = 0.0;
};

SingularityRoles classifySingularities(const Mesh& mesh,
                                       const std::vector<Singularity>& singularities,
                                       const std::vector<PlacedElement>& placed,
                                       const RoleOptions& options = {});

}  // namespace vfd
