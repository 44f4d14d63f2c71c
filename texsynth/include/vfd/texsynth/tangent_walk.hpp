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
#include "vfd/core/mesh/mesh.hpp"

namespace vfd::texsynth {

/// The surface point at `distance` (mesh units) from vertex v in the fan-frame
/// direction `angle` (radians). The walk stops at the boundary (the point
/// where it leaves the surface). Always returns a valid face and barycentric
/// coordinates in [0, 1] that sum to 1.
SurfacePoint walkFromVertex(const Mesh& mesh, int v, double angle, double distance);

/// The fan-frame angle of a 3D vector at vertex v (projected into the plane of
/// the first fan face); 0 for a zero vector.
double fanAngle(const Mesh& mesh, int v, const Vec3& direction);

/// Fan-frame angle of the outgoing half-edge h of its tail vertex.
double halfedgeFanAngle(const Mesh& mesh, int h);

}  // namespace vfd::texsynth
