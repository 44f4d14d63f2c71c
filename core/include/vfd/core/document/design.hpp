#pragma once
// The design document (docs/design.md §4) as plain data. Parsing, validation and
// saving live in design_io.hpp; building the field in design_field.hpp.
// Positions on plane/image domains are document pixel coordinates (x right,
// y down, z = 0); on mesh domains 3D points.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vfd/core/editing/region.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

struct Element {
  ElementType type = ElementType::Source;
  /// Position (z = 0 on plane/image domains).
  Vec3 at = Vec3::Zero();
  /// k of Eq. 3 (> 0). Ignored by regular elements.
  double strength = 1.0;
  /// Rotation of the element's matrix, radians, counter-clockwise on screen
  /// (as seen from outside on a mesh).
  double rotation = 0.0;
  /// Anisotropic scale of the element's matrix along its rotated axes.
  Vec2 scale{1.0, 1.0};
  /// Per-element decay; falls back to Design::decay.
  std::optional<double> decay;
  /// Regular elements: the vector V0 (document coordinates; 3D on meshes).
  Vec3 vector = Vec3::Zero();
};

struct Edit {
  enum class Op { Rotate, Reflect, Smooth, Cancel, Move };
  Op op = Op::Rotate;
  double angle = 0.0;  // Rotate: radians, ccw on screen
  double axis = 0.0;   // Reflect: angle of the mirror line from +x, ccw on screen
  RegionSpec region;   // Rotate/Reflect (optional: Whole), Smooth (required)
  /// Cancel: one or two positions naming singularities; Move: one.
  std::vector<Vec3> singularities;
  Vec3 to = Vec3::Zero();  // Move: target
};

const char* toString(Edit::Op op);

struct Domain {
  enum class Kind { Plane, Image, Mesh };
  Kind kind = Kind::Plane;
  Vec2 size{512, 512};   // Plane: width, height in pixels (Image: from the photo)
  int resolution = 128;  // Plane/Image: cells along the longer side
  std::string path;      // Image/Mesh: as written in the document
  int subdivide = 1;     // Mesh: levels of 4-fold subdivision
};

/// How a mesh domain's basis fields are carried over the surface (paper §6.1):
/// the paper's geodesic polar map with shortest-path transport (fast
/// marching, a projection disk, traced angles), or the vector heat method's
/// log map and parallel transport (Sharp et al. 2019), smooth away from the
/// cut locus. Plane and image domains have none.
enum class Transport { ShortestPath, VectorHeat };

const char* toString(Transport t);

/// How a document's elements become a field: the paper's sum of basis fields
/// (§4.1, §6.1), or the smoothest unit field whose singularities are exactly
/// the designed ones and those the Euler characteristic forces, shaped like
/// each element near it (field/smoothest_field.hpp; every domain kind: on a
/// plane or image the boundary absorbs index, so nothing is forced).
enum class Method { Paper, Smoothest };

const char* toString(Method m);

/// The document's "smoothest" options (method smoothest only). Each element's
/// own field is a hard constraint on the vertices of its face's 1-ring (no
/// weight: its zero, type and Jacobian are the element's) and blended into the
/// smooth field over `support_rings` further rings.
struct SmoothestSettings {
  int support_rings = 2;
};

/// Largest "smoothest.support_rings" a document may ask for.
inline constexpr int kMaxSupportRings = 16;

struct Design {
  int version = 1;
  Domain domain;
  /// Mesh domains: the document's "transport". When set it decides the polar
  /// map method; when empty DesignFieldOptions::polar_map does (default: the
  /// shortest-path transport).
  std::optional<Transport> transport;
  /// The document's "method" (default paper).
  Method method = Method::Paper;
  /// The document's "smoothest" options (used by method smoothest).
  SmoothestSettings smoothest;
  /// Document-wide decay; when absent, 16 / D^2 with D the domain's bounding
  /// box diagonal (docs/design.md §4).
  std::optional<double> decay;
  std::vector<Element> elements;
  std::vector<Edit> edits;
  /// Folder of the document: relative paths inside it resolve against this.
  std::filesystem::path base_dir;

  /// Domain path resolved against base_dir.
  std::filesystem::path resolvedPath() const;
};

}  // namespace vfd
