#pragma once
// Topological analysis of a field (paper §4.2): singularities and the
// skeleton of separatrices.
#include "vfd/core/progress.hpp"
#include "vfd/core/separatrices.hpp"
#include "vfd/core/singularities.hpp"
#include "vfd/core/topology.hpp"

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
  /// Progress callback (stages "singularities", "separatrices").
  ProgressFn progress;
};

/// Singularities (ids 0..n-1 in face order), index sum, and separatrices.
/// Periodic orbits are not searched for (a separatrix that closes on itself
/// ends with End::Loop). Throws nothing for valid fields.
Topology analyze(const VectorField& field, const AnalysisOptions& options = {});

}  // namespace vfd
