#include "vfd/studio/tools.hpp"

#include <algorithm>
#include <cmath>

#include "vfd/core/analysis/polyline_simplification.hpp"

namespace vfd::studio {

const char* toString(Tool tool) {
  switch (tool) {
    case Tool::Select:
      return "select";
    case Tool::Add:
      return "add";
    case Tool::Rotate:
      return "rotate";
    case Tool::Scale:
      return "scale";
    case Tool::Delete:
      return "delete";
    case Tool::Cancel:
      return "cancel";
    case Tool::MoveSingularity:
      return "move singularity";
    case Tool::Lasso:
      return "lasso";
  }
  return "?";
}

void ToolController::setTool(Tool tool) {
  // A gesture under way ends where it is (nothing more is dispatched).
  if (dragged_ >= 0) session_->endGesture();
  down_ = false;
  dragged_ = -1;
  tool_ = tool;
  picked_.clear();
  moving_.reset();
  move_target_.reset();
}

Vec3 ToolController::point(const Vec2& pixel, const PlaneView& view) {
  const Vec2 p = view.unproject(pixel);
  return Vec3(p.x(), p.y(), 0.0);
}

int ToolController::pickElement(const Vec2& pixel, const PlaneView& view, double radius) const {
  int best = -1;
  double best_distance = radius;
  const auto& elements = session_->design().elements;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const double d = (view.project(elements[i].at.head<2>()) - pixel).norm();
    if (d <= best_distance) {
      best_distance = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::optional<Vec3> ToolController::pickSingularity(const Vec2& pixel,
                                                    const PlaneView& view) const {
  const auto snapshot = session_->snapshot();
  if (!snapshot || !snapshot->run) return std::nullopt;
  std::optional<Vec3> best;
  double best_distance = kPickRadius;
  for (const Singularity& s : snapshot->run->report.topology.singularities) {
    const double d = (view.project(s.position.head<2>()) - pixel).norm();
    if (d <= best_distance) {
      best_distance = d;
      best = s.position;
    }
  }
  return best;
}

void ToolController::pointerDown(const Vec2& pixel, const PlaneView& view) {
  down_ = true;
  start_pixel_ = pixel;
  dragged_ = -1;
  switch (tool_) {
    case Tool::Select:
    case Tool::Rotate:
    case Tool::Scale: {
      // Rotate and scale work from a distance (the angle and the ratio are
      // taken about the element): the nearest element within kHandleRadius.
      const int hit = pickElement(pixel, view, tool_ == Tool::Select ? kPickRadius : kHandleRadius);
      session_->selectElement(hit);
      if (hit < 0) return;
      dragged_ = hit;
      start_element_ = session_->design().elements[static_cast<std::size_t>(hit)];
      grab_offset_ = start_element_.at.head<2>() - view.unproject(pixel);
      session_->beginGesture();
      return;
    }
    case Tool::MoveSingularity:
      moving_ = pickSingularity(pixel, view);
      move_target_.reset();
      return;
    case Tool::Lasso:
      lasso_ = {point(pixel, view)};
      lasso_closed_ = false;
      return;
    case Tool::Add:
    case Tool::Delete:
    case Tool::Cancel:
      return;
  }
}

void ToolController::pointerMove(const Vec2& pixel, const PlaneView& view) {
  if (!down_) return;
  if (dragged_ >= 0) {
    Element e = start_element_;
    const Vec2 centre = view.project(start_element_.at.head<2>());
    if (tool_ == Tool::Select) {
      const Vec2 at = view.unproject(pixel) + grab_offset_;
      e.at = Vec3(at.x(), at.y(), start_element_.at.z());
    } else if (tool_ == Tool::Rotate) {
      // Counter-clockwise on screen is positive; the window's y points down.
      const Vec2 a = start_pixel_ - centre, b = pixel - centre;
      if (a.norm() < 1 || b.norm() < 1) return;
      const double turn = std::atan2(-(a.x() * b.y() - a.y() * b.x()), a.dot(b));
      e.rotation = std::remainder(start_element_.rotation + turn, 2 * M_PI);
    } else {  // Scale: the ratio of the distances from the element, both axes
      const double a = (start_pixel_ - centre).norm(), b = (pixel - centre).norm();
      if (a < 1) return;
      const double k = std::clamp(b / a, 0.05, 20.0);
      e.scale = (start_element_.scale * k).cwiseMax(Vec2(0.05, 0.05)).cwiseMin(Vec2(20, 20));
    }
    session_->dispatch(SetElement{dragged_, e});  // refused (off the plane): message shown
    return;
  }
  if (tool_ == Tool::MoveSingularity && moving_) {
    move_target_ = point(pixel, view);
    return;
  }
  if (tool_ == Tool::Lasso && !lasso_closed_ && !lasso_.empty()) {
    const Vec3 p = point(pixel, view);
    if ((view.project(p.head<2>()) - view.project(lasso_.back().head<2>())).norm() >= 2.0)
      lasso_.push_back(p);
  }
}

void ToolController::pointerUp(const Vec2& pixel, const PlaneView& view) {
  if (!down_) return;
  pointerMove(pixel, view);
  down_ = false;
  const bool moved = (pixel - start_pixel_).norm() > 3.0;
  if (dragged_ >= 0) {
    dragged_ = -1;
    session_->endGesture();
    return;
  }
  switch (tool_) {
    case Tool::Add: {
      Element e;
      e.type = add_type_;
      e.at = point(pixel, view);
      if (add_type_ == ElementType::Regular) e.vector = Vec3(1, 0, 0);
      if (session_->dispatch(AddElement{e}))
        session_->selectElement(static_cast<int>(session_->design().elements.size()) - 1);
      return;
    }
    case Tool::Delete: {
      const int hit = pickElement(pixel, view, kPickRadius);
      if (hit >= 0) session_->dispatch(DeleteElement{hit});
      return;
    }
    case Tool::Cancel: {
      const auto hit = pickSingularity(pixel, view);
      if (!hit) {
        picked_.clear();
        return;
      }
      if (!picked_.empty() && (picked_[0] - *hit).norm() == 0.0) return;  // the same one again
      picked_.push_back(*hit);
      if (picked_.size() == 2) {
        Edit edit;
        edit.op = Edit::Op::Cancel;
        edit.singularities = picked_;
        picked_.clear();
        session_->propose(edit);
      }
      return;
    }
    case Tool::MoveSingularity: {
      if (moving_ && moved && move_target_) {
        Edit edit;
        edit.op = Edit::Op::Move;
        edit.singularities = {*moving_};
        edit.to = *move_target_;
        session_->propose(edit);
      }
      moving_.reset();
      move_target_.reset();
      return;
    }
    case Tool::Lasso: {
      std::vector<Vec3> closed = lasso_;
      if (!closed.empty()) closed.push_back(closed.front());
      // Simplified to within half a window pixel: the document stays small.
      std::vector<Vec3> simple = simplifyPolyline(closed, 0.5 / view.scale());
      if (simple.size() >= 2 && simple.front() == simple.back()) simple.pop_back();
      if (simple.size() < 3) {
        clearLasso();
        return;
      }
      lasso_ = std::move(simple);
      lasso_closed_ = true;
      return;
    }
    case Tool::Select:
    case Tool::Rotate:
    case Tool::Scale:
      return;
  }
}

void ToolController::click(const Vec2& pixel, const PlaneView& view) {
  pointerDown(pixel, view);
  pointerUp(pixel, view);
}

bool ToolController::cancelWithPartner() {
  if (tool_ != Tool::Cancel || picked_.size() != 1) return false;
  Edit edit;
  edit.op = Edit::Op::Cancel;
  edit.singularities = picked_;
  picked_.clear();
  return session_->propose(edit);
}

void ToolController::clearLasso() {
  lasso_.clear();
  lasso_closed_ = false;
}

RegionSpec ToolController::region() const {
  RegionSpec r;
  if (lasso_closed_) {
    r.kind = RegionSpec::Kind::Polygon;
    r.polygon = lasso_;
  }
  return r;
}

bool ToolController::smoothRegion() {
  if (!lasso_closed_) return false;
  Edit edit;
  edit.op = Edit::Op::Smooth;
  edit.region = region();
  return session_->propose(edit);
}

bool ToolController::rotateRegion(double angle) {
  Edit edit;
  edit.op = Edit::Op::Rotate;
  edit.angle = angle;
  edit.region = region();
  return session_->propose(edit);
}

bool ToolController::reflectRegion(double axis) {
  Edit edit;
  edit.op = Edit::Op::Reflect;
  edit.axis = axis;
  edit.region = region();
  return session_->propose(edit);
}

}  // namespace vfd::studio
