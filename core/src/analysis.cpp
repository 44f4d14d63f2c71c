#include "vfd/core/analysis.hpp"

namespace vfd {

Topology analyze(const VectorField& field, const AnalysisOptions& options) {
  Topology t;
  report(options.progress, 0.0, "singularities");
  SingularityOptions so = options.singularities;
  so.threads = options.threads;
  t.singularities = findSingularities(field, so);
  for (const auto& s : t.singularities) t.index_sum += s.index;
  if (options.trace_separatrices) {
    report(options.progress, 0.5, "separatrices");
    SeparatrixOptions sep = options.separatrices;
    sep.threads = options.threads;
    t.separatrices = traceSeparatrices(field, t.singularities, sep);
  }
  report(options.progress, 1.0, "done");
  return t;
}

}  // namespace vfd
