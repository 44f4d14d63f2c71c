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
  /// move: the type the singularity arrived as when it differs from its
  /// original one (same Conley class; TopologicalEditResult::arrived_as).
  std::optional<SingularityType> arrived_as;
  int region_faces = 0;
  int changed_vertices = 0;
  double milliseconds = 0.0;
};

/// Which singularities the design asked for (document/singularity_roles.hpp).
struct SingularityRoles {
  /// Per singularity of the report's topology, in order: the index of the
  /// element (Design::elements) it was designed by, -1 for an extra one.
  std::vector<int> element;
  int designed_count = 0;
  int extra_count = 0;
  /// The least number of extra singularities the domain's topology forces
  /// for this design (0 on domains with boundary).
  int forced_extra = 0;
  /// The radius used for `designed` (report coordinates).
  double designed_radius = 0.0;
};

/// Method smoothest: what became of the elements' blends (DesignedField).
struct BlendRecord {
  /// Elements (document order) whose blend was dropped: their own field holds
  /// only on their face's 1-ring.
  std::vector<int> dropped;
  /// Largest angle between an element's field and the smooth field on the
  /// blend rings kept (radians).
  double max_angle = 0.0;
};

struct Report {
  DomainSummary domain;
  FieldTopology topology;
  std::vector<EditRecord> edits;
  /// Designed and extra singularities; absent for a design with no
  /// elements or when the field was not analysed.
  std::optional<SingularityRoles> roles;
  /// Method smoothest only.
  std::optional<BlendRecord> blend;
  /// Plane/image domains: positions, vectors and Jacobians are written in
  /// document coordinates (y down).
  bool planar_document = true;
  /// Separatrices and periodic orbits are written simplified
  /// (simplifyPolyline) to this tolerance, in the report's coordinates, and
  /// the tolerance is written with them; 0 writes every traced point. The
  /// traced topology itself keeps every point.
  double polyline_tolerance = 0.0;
};

/// The tolerance `vfd design` writes its reports with, as a fraction of the
/// domain's bounding-box diagonal: 0.8 pixel on a 640 x 480 plane. Keeps a
/// report on a 150K-vertex mesh well under 2 MB (a traced separatrix has a
/// point every few hundredths of an edge).
inline constexpr double kReportPolylineTolerance = 1e-3;

DomainSummary summarize(const Mesh& mesh);

}  // namespace vfd
