#pragma once
// The studio's mouse tools as a state machine over pointer events in window
// pixels. The window turns each GLFW mouse event into exactly one call here,
// and the tests make the same calls, so every gesture is tested without a
// window. The view (tool_view.hpp) maps pixels to document points: the
// plane's unprojection, or the surface point a mesh view picks, so the tools
// work the same way on both. Element changes go through Session::dispatch; topological edits
// (paper §5: cancel a pair, move a singularity, smooth a lasso region, rotate
// or reflect a region or the whole field) through Session::propose, which
// commits them only when they succeed.
#include <optional>
#include <vector>

#include "vfd/core/field/elements.hpp"
#include "vfd/core/utilities/types.hpp"
#include "vfd/studio/session.hpp"
#include "vfd/studio/tool_view.hpp"

namespace vfd::studio {

enum class Tool {
  Select,           ///< click selects an element, drag moves it
  Add,              ///< click adds an element of the chosen type
  Rotate,           ///< drag about an element (starting near it) turns it
  Scale,            ///< drag away from/towards an element (starting near it) scales it
  Delete,           ///< click deletes an element
  Cancel,           ///< click two singularities to cancel them (or one, then cancelWithPartner)
  MoveSingularity,  ///< drag a singularity to where it should be
  Lasso,            ///< draw a closed region: smooth it, or rotate/reflect it
};

const char* toString(Tool tool);

/// Pick radius of elements and singularities, in window pixels.
inline constexpr double kPickRadius = 12.0;
/// How far from an element a Rotate or Scale drag may start, in window pixels.
inline constexpr double kHandleRadius = 120.0;

class ToolController {
 public:
  explicit ToolController(Session& session) : session_(&session) {}

  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  /// The type the Add tool places.
  void setAddType(ElementType type) { add_type_ = type; }
  ElementType addType() const { return add_type_; }

  /// Left button pressed, moved (button down or not), released at `pixel`.
  void pointerDown(const Vec2& pixel, const ToolView& view);
  void pointerMove(const Vec2& pixel, const ToolView& view);
  void pointerUp(const Vec2& pixel, const ToolView& view);
  /// A click: down and up at the same pixel.
  void click(const Vec2& pixel, const ToolView& view);

  /// Cancel tool: the singularities picked so far (document positions as
  /// the analysis found them), at most one between clicks.
  const std::vector<Vec3>& picked() const { return picked_; }
  /// Cancel tool with one singularity picked: cancel it with the partner the
  /// core chooses (paper §5.3.1). Returns whether the edit was committed.
  bool cancelWithPartner();
  /// Move tool: where the picked singularity would go (while dragging).
  const std::optional<Vec3>& moveTarget() const { return move_target_; }
  /// The lasso being drawn, or the last one closed (document points; on a
  /// mesh the surface points its pixels picked).
  const std::vector<Vec3>& lasso() const { return lasso_; }
  bool lassoClosed() const { return lasso_closed_; }
  void clearLasso();
  /// The region of the last closed lasso (or the whole domain when none).
  RegionSpec region() const;
  /// Whether a press grabbed an element (a drag moves, turns or scales it);
  /// the window orbits a mesh on a Select drag that grabbed none.
  bool grabbing() const { return dragged_ >= 0; }
  /// Lasso edits on the last closed lasso (smooth needs one; rotate and
  /// reflect use the whole domain without one). Each returns whether the edit
  /// was committed (Session::propose).
  bool smoothRegion();
  bool rotateRegion(double angle);
  bool reflectRegion(double axis);

 private:
  /// The element nearest `pixel` within `radius` window pixels, or -1.
  int pickElement(const Vec2& pixel, const ToolView& view, double radius) const;
  /// The analysed singularity nearest `pixel` within kPickRadius.
  std::optional<Vec3> pickSingularity(const Vec2& pixel, const ToolView& view) const;
  /// Adds a pixel to the lasso being drawn.
  void lassoPoint(const Vec2& pixel, const ToolView& view);

  Session* session_;
  Tool tool_ = Tool::Select;
  ElementType add_type_ = ElementType::Source;
  bool down_ = false;
  int dragged_ = -1;                 // element being dragged/rotated/scaled
  Element start_element_;            // its state when the drag began
  Vec2 start_pixel_ = Vec2::Zero();  // where the drag began
  Vec2 grab_offset_ = Vec2::Zero();  // element's pixel minus the cursor's
  std::vector<Vec3> picked_;
  std::optional<Vec3> moving_;  // the singularity being moved
  std::optional<Vec3> move_target_;
  std::vector<Vec3> lasso_;
  std::vector<Vec2> lasso_pixels_;
  RegionSpec region_;
  bool lasso_closed_ = false;
};

}  // namespace vfd::studio
