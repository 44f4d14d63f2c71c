#pragma once
// What a topological editing operation (pair cancellation, singularity
// movement) returns: the edited field, the region it changed and why it failed
// when it did. A failed operation returns the input field unchanged.
#include <optional>
#include <string>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/field/vector_field.hpp"

namespace vfd {

struct TopologicalEditResult {
  bool ok = false;
  /// Empty on success; otherwise one line saying why the edit failed.
  std::string message;
  /// The edited field (a copy of the input when !ok).
  VectorField field;
  /// The region whose interior vertices changed (R for a cancellation, R for
  /// a movement including the target triangle); empty when !ok.
  FaceRegion region;
  /// Vertices whose values changed (sorted); every other value is bit-for-bit
  /// the input's.
  std::vector<int> changed_vertices;
  /// Rotation (radians, counter-clockwise) applied before the operation and
  /// undone after it, and whether a mirror across e1 was applied first.
  double rotation = 0.0;
  bool reflected = false;
  /// Fraction of the separatrix (cancellation) or transverse segment
  /// (movement) whose covering faces formed N for the region used.
  double gamma = 0.0;
  /// Cancellation with one named singularity: the partner chosen (index into
  /// the singularity list passed in), else -1.
  int partner = -1;
  /// Movement: the type the singularity arrived as when it differs from its
  /// original type (same Conley class, see MoveOptions::keep_type); empty
  /// when it arrived as what it was.
  std::optional<SingularityType> arrived_as;
};

}  // namespace vfd
