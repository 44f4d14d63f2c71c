#pragma once
// Scripted sessions (`vfd studio --script S.json`, and the tests): a JSON array
// of steps run through the same ToolController and Session calls the mouse,
// the keys and the menus make. Positions are document coordinates; each is
// projected to the window pixel the view shows it at, and the tool works from
// that pixel, as it does for a click.
//
//   {"tool": "select|add|rotate|scale|delete|cancel|move_singularity|lasso"}
//   {"type": "source|sink|saddle|cw_center|ccw_center|regular"}   the Add tool's type
//   {"click": [x, y]} or {"click": [x, y, z]}
//   {"drag": [[x0, y0], [x1, y1], ...], "steps": N}   N moves per segment (default 10)
//   {"cancel_with_partner": true}
//   {"smooth": true} | {"rotate": radians} | {"reflect": axis radians}   on the lasso or the whole
//   field
//   {"undo": true} | {"redo": true} | {"wait": true}   wait: for the analysis
//   {"save": true} | {"save_as": "path"}   relative to the script's folder
//   {"preview": "painterly|hatching|texsynth", "settings": {...}}   opens the pane and renders
//   (PreviewPanes::render, applySettings); {"wait_preview": "hatching"} waits for its job
// A step that fails (a refused edit) does not stop the script; its message is
// the session's, as in the window.
#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "vfd/studio/preview_panes.hpp"
#include "vfd/studio/session.hpp"
#include "vfd/studio/tool_view.hpp"
#include "vfd/studio/tools.hpp"

namespace vfd::studio {

/// Reads and checks a script. Throws IoError, InvalidInputError
/// ("<file>: steps[3]: unknown step ...").
nlohmann::json loadScript(const std::filesystem::path& file);

/// Runs the steps. `folder` resolves relative save_as paths; `previews` are
/// the window's panes (preview steps are refused without them). Throws
/// InvalidInputError for a malformed step, IoError when a save fails.
void runScript(const nlohmann::json& steps, Session& session, ToolController& tools,
               const ToolView& view, const std::filesystem::path& folder,
               PreviewPanes* previews = nullptr);

}  // namespace vfd::studio
