#pragma once
// What the studio draws over the flow, in the paper's colours (render's
// singularityColor / separatrixColor / periodicOrbitColor, never retyped):
// the design's elements as in paper Fig. 5 (singular elements as boxes in the
// colour of the singularity they make, turned by their rotation and stretched
// by their scale; regular elements as arrows), and the analysed topology
// (singularities as dots with a dark rim, saddles with their eigen-direction
// cross, incoming separatrices green, outgoing red, periodic orbits blue).
// Drawn with Dear ImGui's background draw list: antialiased, under the panels.
#include <imgui.h>

#include "gl/mesh_renderer.hpp"
#include "vfd/core/document/design.hpp"
#include "vfd/studio/analysis_worker.hpp"
#include "vfd/studio/plane_view.hpp"
#include "vfd/studio/tools.hpp"

namespace vfd::studio {

struct OverlayOptions {
  bool elements = true;
  bool singularities = true;
  bool separatrices = true;
  /// Selected element (drawn with a white halo), -1: none.
  int selected = -1;
};

/// Screen radius of an element's box, in window pixels (also its pick radius).
inline constexpr float kElementRadius = 9.0f;

void drawOverlay(ImDrawList& list, const PlaneView& view, const Design& design,
                 const Snapshot* snapshot, const OverlayOptions& options);

/// The same on a mesh domain, in world coordinates for the mesh view (drawn
/// there where the surface is visible): separatrices, periodic orbits,
/// elements as boxes (regular ones as rings), singularities as discs.
MeshOverlay meshOverlay(const Design& design, const Snapshot* snapshot,
                        const OverlayOptions& options);

/// The tools' state: the singularities picked for a cancellation (white
/// rings), the target of a singularity being moved, the lasso.
void drawToolOverlay(ImDrawList& list, const ToolView& view, const ToolController& tools);

}  // namespace vfd::studio
