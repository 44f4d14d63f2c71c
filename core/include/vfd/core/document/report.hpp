#pragma once
// The analysis report (docs/design.md §5) as plain data; JSON in report_io.hpp.
#include <optional>
#include <string>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/document/design.hpp"

namespace vfd {

struct DomainSummary {
  int vertices = 0;
  int faces = 0;
  int euler_characteristic = 0;
  int boundary_loops = 0;
};

struct EditRecord {
  Edit::Op op = Edit::Op::Rotate;
  bool ok = false;
  std::string message;
  std::optional<Vec3> partner;  // cancel with one singularity: partner chosen
  int region_faces = 0;
  int changed_vertices = 0;
  double milliseconds = 0.0;
};

struct Report {
  DomainSummary domain;
  FieldTopology topology;
  std::vector<EditRecord> edits;
  /// Plane/image domains: positions, vectors and Jacobians are written in
  /// document coordinates (y down).
  bool planar_document = true;
};

DomainSummary summarize(const Mesh& mesh);

}  // namespace vfd
