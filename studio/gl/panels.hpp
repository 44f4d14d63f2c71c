#pragma once
// The studio's Dear ImGui panels: the menu bar, the design panel (domain,
// elements with their inspector, edits, topology) and the status bar. Every
// change they make goes through Session::dispatch, undo() or redo().
#include <filesystem>
#include <string>

#include "gl/flow_renderer.hpp"
#include "gl/overlay.hpp"
#include "vfd/studio/session.hpp"

namespace vfd::studio {

/// The window's state that is not part of the document.
struct UiState {
  bool animate = true;
  OverlayOptions overlay;
  FlowSettings flow;
  /// Element type the "Add" button places.
  int add_type = 0;
  /// Set by the panels, handled by the window.
  bool fit_view = false;
  bool quit = false;
  bool screenshot = false;
  /// The last screenshot written (shown in the status bar).
  std::string notice;
  /// Frame statistics (ms) for the status bar.
  double frame_ms = 0.0;
  /// Width of the design panel in window pixels (the view is right of it).
  float panel_width = 330.0f;
  float menu_height = 0.0f;
  float status_height = 0.0f;
};

/// Draws the panels for this frame and applies what the user did.
void drawPanels(Session& session, UiState& ui);

}  // namespace vfd::studio
