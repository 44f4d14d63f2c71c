#pragma once
// Geodesic distance on a triangle mesh by fast marching (Kimmel and Sethian
// 1998): a Dijkstra-like sweep whose triangle update solves for a planar wave
// front through two known vertices, with obtuse corners split by a virtual
// edge to a vertex found by unfolding the neighbouring triangles into the
// corner's plane (so every update happens in an acute triangle).
#include <limits>
#include <memory>
#include <vector>

#include "vfd/core/mesh.hpp"

namespace vfd {

/// Local solver of the triangle update.
enum class Wavefront {
  /// Kimmel-Sethian: a planar front through the two known vertices.
  Planar,
  /// A circular front from a virtual source unfolded into the triangle's
  /// plane (exact on the plane and on developable surfaces; more accurate
  /// near a point source).
  Circular,
};

struct FastMarchingOptions {
  /// Local update; both use the same obtuse-corner unfolding.
  Wavefront wavefront = Wavefront::Circular;
  /// Split obtuse corners by unfolding (Kimmel-Sethian §4). Without it an
  /// obtuse corner falls back to edge (Dijkstra) updates more often.
  bool unfold_obtuse = true;
  /// Start the 1-rings of the source face's vertices at their straight-line
  /// distance (not only the face's own three vertices).
  bool seed_one_ring = true;
  /// Maximum number of triangles unfolded while searching for the virtual
  /// vertex of one obtuse corner.
  int max_unfold_steps = 12;
  /// Vertices farther than this (mesh units) are left at infinity and the
  /// sweep stops there. Infinity marches the whole component.
  double max_distance = std::numeric_limits<double>::infinity();
};

/// Fast marching solver for one mesh. The constructor precomputes the corner
/// geometry and the virtual (unfolded) vertices of obtuse corners once; each
/// distance() call is then a single sweep. Thread-safe for concurrent
/// distance() calls.
class FastMarching {
 public:
  /// Throws InvalidInputError when mesh is null.
  explicit FastMarching(std::shared_ptr<const Mesh> mesh, const FastMarchingOptions& options = {});

  const Mesh& mesh() const { return *mesh_; }

  /// Geodesic distance (mesh units) from a surface point to every vertex;
  /// infinity for vertices in other components or beyond max_distance. The
  /// source face's vertices (and their 1-rings, see seed_one_ring) start at
  /// their straight-line distance.
  /// Throws InvalidInputError when the point's face is out of range.
  std::vector<double> distance(const SurfacePoint& source) const;

  /// Distance from several points at once (the minimum over them).
  std::vector<double> distance(const std::vector<SurfacePoint>& sources) const;

  /// Number of obtuse corners that found a virtual vertex by unfolding.
  int splitCorners() const { return split_corners_; }

 private:
  struct Split {
    int vertex = -1;    // virtual vertex D
    double dx = 0, dy = 0;  // D in the corner's 2D frame (x along the first edge)
  };
  std::shared_ptr<const Mesh> mesh_;
  FastMarchingOptions options_;
  // Per corner h = 3f + c (vertex P): its two neighbours A (along the
  // corner's first edge) and B in a 2D frame with P at the origin and A on
  // +x. Vertex ids here and below are internal: vertices are renumbered in
  // breadth-first order so that a sweep touches nearby memory.
  struct Corner {
    int p = -1, a = -1, b = -1;
    int split = -1;   // index into splits_ or -1
    double la = 0;    // A = (la, 0)
    double bx = 0, by = 0;  // B
    double lb = 0;    // |B|
  };
  std::vector<Corner> corners_;
  // For every internal vertex v, copies of the corners of its fan's other two
  // vertices (both neighbours of v), stored contiguously (CSR); `from_a`
  // says whether v is the corner's A.
  struct RingEntry {
    Corner corner;
    bool from_a = false;
  };
  std::vector<int> ring_start_;
  std::vector<RingEntry> ring_;
  std::vector<int> to_internal_, to_original_;
  std::vector<Split> splits_;
  std::vector<int> split_corner_;  // splits_[i] belongs to corner split_corner_[i]
  // For every vertex D, the corners that use D as their virtual vertex (CSR).
  std::vector<int> virtual_start_, virtual_corners_;
  int split_corners_ = 0;
};

/// One-shot convenience: builds a FastMarching and runs one sweep.
std::vector<double> fastMarchingDistance(std::shared_ptr<const Mesh> mesh,
                                         const SurfacePoint& source,
                                         const FastMarchingOptions& options = {});

}  // namespace vfd
