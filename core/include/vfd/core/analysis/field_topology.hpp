#pragma once
// Results of field analysis: singularities, separatrices, periodic orbits.
#include <complex>
#include <string>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

enum class SingularityType {
  Source,
  Sink,
  Saddle,
  CwCenter,
  CcwCenter,
  RepellingFocus,
  AttractingFocus,
  Degenerate
};
const char* toString(SingularityType t);

/// The Conley index class of an isolated singularity (paper §5.3): a node and
/// a focus of the same stability have the same Conley index (that of a
/// repeller or an attractor), so editing may turn one into the other. A
/// center is not isolated by the block of a source or a sink (its orbits are
/// closed), so it is its own class; degenerate singularities are not classed.
enum class ConleyClass { Repeller, Attractor, Saddle, Rotation, Degenerate };
ConleyClass conleyClass(SingularityType t);
const char* toString(ConleyClass c);

struct Singularity {
  int id = 0;
  SingularityType type = SingularityType::Degenerate;
  int index = 0;       // Poincaré index of its face
  SurfacePoint point;  // face + barycentric
  Vec3 position = Vec3::Zero();
  /// Jacobian in the face frame (right-handed about the normal). For plane
  /// domains the report converts it to document (y-down) coordinates.
  Mat2 jacobian = Mat2::Zero();
  std::complex<double> eigenvalues[2];
  /// Saddles: unit eigen-directions as 3D tangent vectors (both signs of each
  /// are separatrix directions).
  Vec3 incoming = Vec3::Zero();
  Vec3 outgoing = Vec3::Zero();
};

struct Separatrix {
  enum class Kind { Outgoing, Incoming };
  enum class End { Singularity, Boundary, Loop, MaxLength, Stalled };
  int saddle = 0;
  Kind kind = Kind::Outgoing;
  std::vector<Vec3> points;
  /// Face of each point (same length as points).
  std::vector<int> faces;
  End end = End::MaxLength;
  int end_singularity = -1;  // End::Singularity
  double length = 0.0;
};

struct PeriodicOrbit {
  std::vector<Vec3> points;
  bool attracting = false;
};

struct FieldTopology {
  std::vector<Singularity> singularities;
  std::vector<Separatrix> separatrices;
  std::vector<PeriodicOrbit> periodic_orbits;
  int index_sum = 0;
};

}  // namespace vfd
