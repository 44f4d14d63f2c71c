#pragma once
// The point hierarchy of the surface synthesis: the domain mesh refined by
// repeated 1 -> 4 midpoint subdivision (mesh/subdivision.hpp), so the levels
// are about 4x apart in points and nested (level l's vertices are the first
// vertices of level l + 1, the rest are its edge midpoints), and the up- and
// down-sampling between levels is the subdivision's own stencil. Midpoint
// subdivision does not move points, so every level is the same surface and
// the designed field transfers to every level exactly (Eq. 10 at each
// vertex's point on the domain mesh).
#include <memory>
#include <vector>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/mesh/mesh.hpp"

namespace vfd::texsynth {

struct SurfaceLevel {
  std::shared_ptr<const Mesh> mesh;
  /// Per vertex: the field's direction as a fan-frame angle (tangent_walk.hpp).
  std::vector<double> angle;
  /// Per vertex: the field's unit direction as a 3D vector (zero where the
  /// field vanishes).
  std::vector<Vec3> direction;
  /// Per vertex: the field's magnitude there.
  std::vector<double> magnitude;
  /// Per vertex: the texture scale (SurfaceHierarchyOptions::scale
  /// interpolated linearly over the domain faces; 1 without one).
  std::vector<double> scale;
  /// Sample spacing of the level (its mean edge length, mesh units).
  double spacing = 0;
};

struct SurfaceHierarchyOptions {
  /// Levels wanted (coarse to fine, each 4x the points of the last).
  int levels = 3;
  /// The finest level gets at least this many vertices when subdivision can
  /// reach it (the domain mesh is subdivided until it has).
  int points = 100000;
  /// Texture scale per vertex of the field's mesh (texture_scale.hpp), or
  /// empty for 1 everywhere.
  std::vector<double> scale;
  /// Worker threads (0 = all); the result does not depend on it.
  int threads = 0;
};

/// Levels coarsest first; the last is the finest. When the domain mesh is
/// already denser than `points` there are fewer subdivisions than levels - 1
/// and the coarsest levels are the domain mesh itself or missing: the result
/// holds min(levels, subdivisions + 1) levels. Throws InvalidInputError for
/// levels < 1 or points < 1, a scale that is not one positive value per
/// vertex, or when the finest level would exceed 2^26 faces.
std::vector<SurfaceLevel> buildSurfaceHierarchy(const VectorField& field,
                                                const SurfaceHierarchyOptions& options = {});

}  // namespace vfd::texsynth
