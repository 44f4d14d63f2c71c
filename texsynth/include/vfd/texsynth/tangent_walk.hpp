#pragma once
// Straight walks on a triangle mesh from a vertex: the surface point reached
// by going a given distance in a given tangent direction, unfolding each face
// crossed into the plane of the previous one (a discrete geodesic). This is
// how a point's K x K neighbourhood, laid out in its tangent plane, lands on
// the surface (Turk 2001 and Wei and Levoy 2001 flatten the same way).
//
// Directions at a vertex are angles in its "fan frame": measured
// counter-clockwise about the normal from the first edge of the vertex's first
// outgoing half-edge (Mesh::outgoing(v)[0]), in the unfolded star of the
// vertex, which for a non-Euclidean vertex is scaled to a full turn.
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd::texsynth {

/// The surface point at `distance` (mesh units) from vertex v in the fan-frame
/// direction `angle` (radians). The walk stops at the boundary (the point
/// where it leaves the surface). Always returns a valid face and barycentric
/// coordinates in [0, 1] that sum to 1.
SurfacePoint walkFromVertex(const Mesh& mesh, int v, double angle, double distance);

/// Every half-edge's unit vector in its face's frame (half-edge 3f + k runs
/// from corner k to corner k + 1 of face f), for walks that cross each edge
/// many times (a synthesis walks every vertex's neighbourhood): the walk
/// would normalise the two edges of each crossing, these are the same bits.
class EdgeDirections {
 public:
  explicit EdgeDirections(const Mesh& mesh, int threads = 0);
  const Vec2& operator[](int h) const { return unit_[h]; }

 private:
  std::vector<Vec2> unit_;
};

/// A fixed set of walks from a vertex (a neighbourhood's sample pattern),
/// done ray by ray: stops with the same angle share one walk, which emits each
/// stop where it reaches that stop's distance. A K x K grid has about half as
/// many rays as points, and the shared walks cover ~1.7x less distance.
class WalkFan {
 public:
  /// The point at angle `base + angle` and distance `(scale * step) * length`
  /// from the vertex (base and step are given per walk).
  struct Stop {
    double angle = 0;
    double length = 0;
    double scale = 1;
  };
  explicit WalkFan(const std::vector<Stop>& stops);
  /// out[k] (one per stop, in the order given) is, bit for bit,
  /// walkFromVertex(mesh, v, base + stops[k].angle,
  /// (stops[k].scale * step) * stops[k].length).
  /// `directions` (of this mesh) only saves time: the points are the same.
  void walk(const Mesh& mesh, int v, double base, double step, SurfacePoint* out,
            const EdgeDirections* directions = nullptr) const;
  size_t size() const { return stops_.size(); }

 private:
  struct Ray {
    double angle;
    int first, count;  // into order_
  };
  std::vector<Stop> stops_;
  std::vector<int> order_;  // stop indices, ray by ray
  std::vector<Ray> rays_;
  int longest_ = 0;  // most stops on one ray
};

/// The fan-frame angle of a 3D vector at vertex v (projected into the plane of
/// the first fan face); 0 for a zero vector.
double fanAngle(const Mesh& mesh, int v, const Vec3& direction);

/// Fan-frame angle of the outgoing half-edge h of its tail vertex.
double halfedgeFanAngle(const Mesh& mesh, int h);

}  // namespace vfd::texsynth
