#include "vfd/studio/script.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

[[noreturn]] void bad(std::size_t index, const std::string& what) {
  throw InvalidInputError("steps[" + std::to_string(index) + "]: " + what);
}

/// The window pixel of a document position [x, y] or [x, y, z].
Vec2 pixelOf(const json& p, std::size_t index, const ToolView& view) {
  if (!p.is_array() || p.size() < 2 || p.size() > 3 ||
      !std::all_of(p.begin(), p.end(), [](const json& c) { return c.is_number(); }))
    bad(index, "a position is [x, y] or [x, y, z] in document coordinates");
  const Vec3 at(p[0].get<double>(), p[1].get<double>(), p.size() == 3 ? p[2].get<double>() : 0.0);
  const auto pixel = view.pixelOf(at);
  if (!pixel) bad(index, "the position is behind the view");
  return *pixel;
}

Tool toolOf(const std::string& name, std::size_t index) {
  for (Tool t : {Tool::Select, Tool::Add, Tool::Rotate, Tool::Scale, Tool::Delete, Tool::Cancel,
                 Tool::MoveSingularity, Tool::Lasso}) {
    std::string n = toString(t);
    for (char& c : n)
      if (c == ' ') c = '_';
    if (n == name) return t;
  }
  bad(index, "unknown tool \"" + name + "\"");
}

ElementType typeOf(const std::string& name, std::size_t index) {
  for (ElementType t : {ElementType::Source, ElementType::Sink, ElementType::Saddle,
                        ElementType::CwCenter, ElementType::CcwCenter, ElementType::Regular})
    if (name == toString(t)) return t;
  bad(index, "unknown element type \"" + name + "\"");
}

void runStep(const json& step, std::size_t index, Session& session, ToolController& tools,
             const ToolView& view, const fs::path& folder, PreviewPanes* previews) {
  if (!step.is_object() || step.size() < 1) bad(index, "a step is an object");
  const std::string key = step.begin().key();
  const json& value = step.begin().value();
  if (key == "tool" && value.is_string()) {
    tools.setTool(toolOf(value.get<std::string>(), index));
  } else if (key == "type" && value.is_string()) {
    tools.setAddType(typeOf(value.get<std::string>(), index));
  } else if (key == "click") {
    tools.click(pixelOf(value, index, view), view);
  } else if (key == "drag") {
    if (!value.is_array() || value.size() < 2) bad(index, "a drag is a list of 2+ positions");
    const int steps = step.contains("steps") ? step["steps"].get<int>() : 10;
    std::vector<Vec2> points;
    for (const json& p : value) points.push_back(pixelOf(p, index, view));
    tools.pointerDown(points[0], view);
    for (std::size_t k = 1; k < points.size(); ++k)
      for (int s = 1; s <= steps; ++s)
        tools.pointerMove(points[k - 1] + (points[k] - points[k - 1]) * s / steps, view);
    tools.pointerUp(points.back(), view);
  } else if (key == "cancel_with_partner") {
    tools.cancelWithPartner();
  } else if (key == "smooth") {
    tools.smoothRegion();
  } else if (key == "rotate" && value.is_number()) {
    tools.rotateRegion(value.get<double>());
  } else if (key == "reflect" && value.is_number()) {
    tools.reflectRegion(value.get<double>());
  } else if (key == "undo") {
    session.undo();
  } else if (key == "redo") {
    session.redo();
  } else if (key == "wait") {
    session.waitIdle();
  } else if (key == "save") {
    session.save();
  } else if (key == "save_as" && value.is_string()) {
    const fs::path p(value.get<std::string>());
    session.saveAs(p.is_absolute() ? p : folder / p);
  } else if ((key == "preview" || key == "wait_preview") && value.is_string()) {
    if (!previews) bad(index, "previews need the window");
    PreviewKind kind{};
    try {
      kind = previewKindFromString(value.get<std::string>());
      if (key == "preview" && step.contains("settings"))
        previews->applySettings(kind, step["settings"]);
    } catch (const InvalidInputError& e) {
      bad(index, e.what());
    }
    if (key == "wait_preview")
      previews->worker(kind).waitIdle();
    else
      previews->render(kind, session.snapshot().get());
  } else {
    bad(index, "unknown step \"" + key + "\"");
  }
}

}  // namespace

json loadScript(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError(file.string() + ": cannot read the script");
  const json steps = json::parse(in, nullptr, false);
  if (steps.is_discarded() || !steps.is_array())
    throw InvalidInputError(file.string() + ": a script is a JSON array of steps");
  return steps;
}

void runScript(const json& steps, Session& session, ToolController& tools, const ToolView& view,
               const fs::path& folder, PreviewPanes* previews) {
  for (std::size_t i = 0; i < steps.size(); ++i)
    runStep(steps[i], i, session, tools, view, folder, previews);
}

}  // namespace vfd::studio
