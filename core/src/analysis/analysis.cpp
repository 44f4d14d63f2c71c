#include "vfd/core/analysis/analysis.hpp"

#include <algorithm>
#include <limits>

namespace vfd {

std::vector<PeriodicOrbit> periodicOrbitsOf(const std::vector<Separatrix>& separatrices,
                                            double closed, double same) {
  std::vector<PeriodicOrbit> orbits;
  for (const Separatrix& s : separatrices) {
    if (s.end != Separatrix::End::Loop || s.points.size() < 4) continue;
    const Vec3& end = s.points.back();
    // The latest earlier pass near the end point, a turn (more than 4 closed
    // distances of arc, so not the end's own neighbours) back.
    int begin = -1;
    double arc = 0;
    for (int i = static_cast<int>(s.points.size()) - 2; i >= 0; --i) {
      arc += (s.points[i + 1] - s.points[i]).norm();
      if (arc > 4 * closed + (s.points[i] - end).norm() && (s.points[i] - end).norm() <= closed) {
        begin = i;
        break;
      }
    }
    if (begin < 0) continue;
    PeriodicOrbit o;
    o.points.assign(s.points.begin() + begin, s.points.end());
    o.attracting = s.kind == Separatrix::Kind::Outgoing;
    bool known = false;
    for (const PeriodicOrbit& other : orbits) {
      if (other.attracting != o.attracting) continue;
      double best = std::numeric_limits<double>::infinity();
      for (const Vec3& p : other.points) best = std::min(best, (p - o.points.front()).norm());
      if (best <= same) known = true;
    }
    if (!known) orbits.push_back(std::move(o));
  }
  return orbits;
}

FieldTopology analyze(const VectorField& field, const AnalysisOptions& options) {
  FieldTopology t;
  report(options.progress, 0.0, "singularities");
  SingularityOptions so = options.singularities;
  so.threads = options.threads;
  t.singularities =
      options.known_singularities ? *options.known_singularities : findSingularities(field, so);
  for (const auto& s : t.singularities) t.index_sum += s.index;
  if (options.trace_separatrices) {
    report(options.progress, 0.5, "separatrices");
    SeparatrixOptions sep = options.separatrices;
    sep.threads = options.threads;
    t.separatrices = traceSeparatrices(field, t.singularities, sep);
    // A loop closes within loop_tolerance; orbits closer than half an edge
    // are one.
    const double edge = field.mesh().meanEdgeLength();
    t.periodic_orbits =
        periodicOrbitsOf(t.separatrices, 1.01 * sep.trace.loop_tolerance * edge, 0.5 * edge);
  }
  report(options.progress, 1.0, "done");
  return t;
}

}  // namespace vfd
