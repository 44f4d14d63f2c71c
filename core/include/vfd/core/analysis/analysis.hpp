#pragma once
// Topological analysis of a field (paper §4.2): singularities and the
// skeleton of separatrices.
#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/utilities/progress.hpp"

namespace vfd {

struct AnalysisOptions {
  /// Locating and classifying singularities.
  SingularityOptions singularities;
  /// Tracing the separatrices of every saddle.
  SeparatrixOptions separatrices;
  /// Trace separatrices (false: singularities only).
  bool trace_separatrices = true;
  /// Worker threads for every stage (0 = all hardware threads); overrides the
  /// stages' own thread counts.
  int threads = 0;
  /// When set: the field's singularities exactly as findSingularities(field,
  /// singularities) gives them (e.g. AppliedEdits::singularities); they are
  /// used instead of being found again.
  const std::vector<Singularity>* known_singularities = nullptr;
  /// Progress callback (stages "singularities", "separatrices").
  ProgressFn progress;
};

/// Singularities (ids 0..n-1 in face order), index sum, separatrices, and the
/// periodic orbits that separatrices wind onto: a separatrix ending with
/// End::Loop has converged to a limit cycle, which is attracting when it was
/// traced forward (outgoing) and repelling when traced backward (incoming).
/// Orbits are not searched for otherwise. Throws nothing for valid fields.
FieldTopology analyze(const VectorField& field, const AnalysisOptions& options = {});

/// The closed orbits that Loop-ending separatrices reached: the last turn of
/// each, from its earlier pass within `closed` mesh units of the end point
/// (the tracer's loop tolerance) to the end; one per orbit: a turn starting
/// within `same` of an earlier orbit's points (of the same stability) is that
/// orbit.
std::vector<PeriodicOrbit> periodicOrbitsOf(const std::vector<Separatrix>& separatrices,
                                            double closed, double same);

}  // namespace vfd
