#pragma once
// Running a design document's `edits` list (docs/design.md §4) on its field, in
// order, each edit on the field the previous ones left. Every edit yields an
// EditRecord for the report (document/report.hpp); a failed edit leaves the field
// exactly as it was and says why, and the next edit still runs.
//
//   rotate   R_theta on the vertices of the region's faces (whole domain when
//            no region), `angle` counter-clockwise on screen;
//   reflect  mirror across the line at `axis` (on a curved mesh in a disk
//            region, the axis in a frame transported from its center);
//   smooth   flow smoothing of the region's interior vertices (§5.2);
//   cancel   pair cancellation (§5.3.1); with one position the partner is
//            chosen automatically and reported;
//   move     singularity movement to `to` (§5.3.2).
// A singularity is named by a position: the nearest singularity of the
// current field (document coordinates on a plane, 3D on a mesh).
#include <optional>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/document/design.hpp"
#include "vfd/core/document/report.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/editing/movement.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/utilities/progress.hpp"

namespace vfd {

struct ApplyEditsOptions {
  /// Pair cancellation settings.
  CancelOptions cancel;
  /// Singularity movement settings.
  MoveOptions move;
  /// Locating and classifying the singularities that positions name.
  SingularityOptions singularities;
  /// Called after each edit (stage "edits", fraction of the edits done).
  ProgressFn progress;
};

struct AppliedEdits {
  /// The field after every edit.
  VectorField field;
  /// One result per edit, in document order.
  std::vector<EditRecord> results;
  /// Per edit: the faces of the region it changed (empty when it failed) —
  /// what `vfd design --show-regions` outlines.
  std::vector<FaceRegion> regions;
  /// When the edits had to find singularities (a cancel or a move): those of
  /// `field`, exactly findSingularities(field, options.singularities), kept
  /// up to date edit by edit from the vertices each edit changed. Hand it to
  /// analyze (AnalysisOptions::known_singularities) to skip finding them again.
  std::optional<std::vector<Singularity>> singularities;
};

/// Applies design.edits to field (the design's field from buildDesignField).
/// Never throws for an edit that cannot be carried out: its result says why
/// (message prefixed with "edits[i]"). Throws InvalidInputError only when
/// field has no mesh.
AppliedEdits applyEdits(const VectorField& field, const Design& design,
                        const ApplyEditsOptions& options = {});

/// Runs one edit on field; same conventions as applyEdits (`index` only
/// names the edit in messages).
AppliedEdits applyEdit(const VectorField& field, const Edit& edit, int index,
                       const ApplyEditsOptions& options = {});

}  // namespace vfd
