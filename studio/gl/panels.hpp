#pragma once
// The studio's Dear ImGui panels: the menu bar, the design panel (domain,
// elements with their inspector, edits, topology) and the status bar. Every
// change they make goes through Session::dispatch, undo() or redo().
#include <filesystem>
#include <string>

#include "gl/flow_renderer.hpp"
#include "gl/overlay.hpp"
#include "vfd/studio/session.hpp"
#include "vfd/studio/tools.hpp"

namespace vfd::studio {

/// The window's state that is not part of the document.
struct UiState {
  bool animate = true;
  OverlayOptions overlay;
  FlowSettings flow;
  /// Element type the "Add" button and the Add tool place.
  int add_type = 0;
  /// Region edits' sliders (radians).
  float rotate_angle = 0.5f;
  float reflect_axis = 0.0f;
  /// File dialogs: the path being typed.
  std::string dialog_path;
  bool open_dialog = false;
  bool save_as_dialog = false;
  /// A document to open once the user has answered about unsaved changes,
  /// and the one to open now (the window opens it).
  std::string pending_open;
  std::string open_now;
  /// Quit asked for (the window's close button, the menu, Ctrl+Q); `quit`
  /// once the user has answered about unsaved changes.
  bool quit_requested = false;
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
void drawPanels(Session& session, ToolController& tools, UiState& ui);

}  // namespace vfd::studio
