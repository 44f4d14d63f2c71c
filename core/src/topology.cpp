#include "vfd/core/topology.hpp"

#include "vfd/core/report.hpp"

namespace vfd {

const char* toString(SingularityType t) {
  switch (t) {
    case SingularityType::Source: return "source";
    case SingularityType::Sink: return "sink";
    case SingularityType::Saddle: return "saddle";
    case SingularityType::CwCenter: return "cw_center";
    case SingularityType::CcwCenter: return "ccw_center";
    case SingularityType::RepellingFocus: return "repelling_focus";
    case SingularityType::AttractingFocus: return "attracting_focus";
    case SingularityType::Degenerate: return "degenerate";
  }
  return "?";
}

DomainSummary summarize(const Mesh& mesh) {
  DomainSummary s;
  s.vertices = mesh.numVertices();
  s.faces = mesh.numFaces();
  s.euler_characteristic = mesh.eulerCharacteristic();
  s.boundary_loops = static_cast<int>(mesh.boundaryLoops().size());
  return s;
}

}  // namespace vfd
