#include "gl/panels.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "vfd/core/field/elements.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/render/field_picture.hpp"
#include "vfd/studio/autosave.hpp"
#include "vfd/studio/recent_files.hpp"

namespace vfd::studio {

namespace {

constexpr ElementType kTypes[] = {ElementType::Source,    ElementType::Sink,
                                  ElementType::Saddle,    ElementType::CwCenter,
                                  ElementType::CcwCenter, ElementType::Regular};
constexpr const char* kTypeNames[] = {"source",    "sink",       "saddle",
                                      "cw center", "ccw center", "regular"};

int typeIndex(ElementType t) {
  for (int k = 0; k < 6; ++k)
    if (kTypes[k] == t) return k;
  return 0;
}

ImVec4 textColourOf(const Rgb& c) {
  return ImVec4(c.r, c.g, c.b, 1.0f);
}

/// Runs a widget that edits a copy of element `index`: a change is dispatched
/// as SetElement, and an activation/deactivation opens/closes the gesture so a
/// whole drag of the widget is one undo step.
template <class Widget>
void elementWidget(Session& session, int index, Widget&& widget) {
  Element e = session.design().elements[static_cast<std::size_t>(index)];
  const bool changed = widget(e);
  if (ImGui::IsItemActivated()) session.beginGesture();
  if (changed) session.dispatch(SetElement{index, e});
  if (ImGui::IsItemDeactivated()) session.endGesture();
}

void saveNow(Session& session, UiState& ui) {
  if (session.file().untitled()) {
    ui.save_as_dialog = true;
    ui.dialog_path = (std::filesystem::current_path() / "untitled.json").string();
    return;
  }
  try {
    session.save();
    ui.notice = "saved " + session.file().path().string();
  } catch (const Error& e) {
    ui.notice = std::string("save failed: ") + e.what();
  }
}

void menuBar(Session& session, UiState& ui) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) {
      ui.open_dialog = true;
      ui.dialog_path = session.file().untitled() ? std::filesystem::current_path().string() + "/"
                                                 : session.file().path().string();
    }
    const RecentFiles recent;
    if (ImGui::BeginMenu("Open Recent", !recent.entries().empty())) {
      for (const auto& p : recent.entries()) {
        const bool exists = std::filesystem::exists(p);
        if (ImGui::MenuItem(p.string().c_str(), nullptr, false, exists))
          ui.pending_open = p.string();
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) saveNow(session, ui);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) {
      ui.save_as_dialog = true;
      ui.dialog_path = session.file().untitled()
                           ? (std::filesystem::current_path() / "untitled.json").string()
                           : session.file().path().string();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) ui.screenshot = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) ui.quit_requested = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undo = "Undo " + session.history().undoLabel();
    const std::string redo = "Redo " + session.history().redoLabel();
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, session.canUndo())) session.undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, session.canRedo())) session.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit", "F")) ui.fit_view = true;
    ImGui::MenuItem("Animate the flow", "Space", &ui.animate);
    ImGui::MenuItem("Elements", nullptr, &ui.overlay.elements);
    ImGui::MenuItem("Singularities", nullptr, &ui.overlay.singularities);
    ImGui::MenuItem("Separatrices", nullptr, &ui.overlay.separatrices);
    ImGui::EndMenu();
  }
  ui.menu_height = ImGui::GetWindowSize().y;
  ImGui::EndMainMenuBar();
}

void domainSection(const Session& session) {
  const Design& d = session.design();
  const auto snapshot = session.snapshot();
  switch (d.domain.kind) {
    case Domain::Kind::Plane:
      ImGui::Text("plane %g x %g, %d cells", d.domain.size.x(), d.domain.size.y(),
                  d.domain.resolution);
      break;
    case Domain::Kind::Image:
      ImGui::Text("photo %s", d.domain.path.c_str());
      break;
    case Domain::Kind::Mesh:
      ImGui::Text("mesh %s, subdivide %d", d.domain.path.c_str(), d.domain.subdivide);
      break;
  }
  if (snapshot && snapshot->run)
    ImGui::TextDisabled("%d vertices, %d faces", snapshot->run->designed.mesh->numVertices(),
                        snapshot->run->designed.mesh->numFaces());
}

void elementsSection(Session& session, UiState& ui) {
  const Design& d = session.design();
  const bool mesh = d.domain.kind == Domain::Kind::Mesh;
  if (!mesh) {
    ImGui::SetNextItemWidth(120);
    ImGui::Combo("##addtype", &ui.add_type, kTypeNames, 6);
    ImGui::SameLine();
  }
  if (!mesh && ImGui::Button("Add at the centre")) {
    Element e;
    e.type = kTypes[ui.add_type];
    const Vec2 size = d.domain.kind == Domain::Kind::Plane
                          ? d.domain.size
                          : (session.snapshot() && session.snapshot()->run
                                 ? session.snapshot()->run->designed.size
                                 : Vec2(0, 0));
    e.at = Vec3(size.x() / 2, size.y() / 2, 0);
    if (e.type == ElementType::Regular) e.vector = Vec3(1, 0, 0);
    if (session.dispatch(AddElement{e}))
      session.selectElement(static_cast<int>(session.design().elements.size()) - 1);
  }
  if (ImGui::BeginListBox("##elements", ImVec2(-1, 6 * ImGui::GetTextLineHeightWithSpacing()))) {
    for (std::size_t i = 0; i < d.elements.size(); ++i) {
      const Element& e = d.elements[i];
      char label[96];
      if (mesh)
        std::snprintf(label, sizeof label, "%zu  %-10s (%.3f, %.3f, %.3f)", i, toString(e.type),
                      e.at.x(), e.at.y(), e.at.z());
      else
        std::snprintf(label, sizeof label, "%zu  %-10s (%.1f, %.1f)", i, toString(e.type), e.at.x(),
                      e.at.y());
      if (ImGui::Selectable(label, session.selectedElement() == static_cast<int>(i)))
        session.selectElement(static_cast<int>(i));
    }
    ImGui::EndListBox();
  }
  const int sel = session.selectedElement();
  if (sel < 0) {
    ImGui::TextDisabled("click an element in the view or the list to edit it");
    return;
  }
  ImGui::PushID(sel);
  elementWidget(session, sel, [](Element& e) {
    int t = typeIndex(e.type);
    const bool changed = ImGui::Combo("type", &t, kTypeNames, 6);
    if (changed) {
      e.type = kTypes[t];
      if (e.type == ElementType::Regular && e.vector.isZero()) e.vector = Vec3(1, 0, 0);
    }
    return changed;
  });
  elementWidget(session, sel, [mesh](Element& e) {
    float at[3] = {static_cast<float>(e.at.x()), static_cast<float>(e.at.y()),
                   static_cast<float>(e.at.z())};
    // On a mesh the point is snapped to the surface when the field is built.
    const bool changed =
        mesh ? ImGui::DragFloat3("at", at, 0.002f) : ImGui::DragFloat2("at", at, 0.5f);
    if (changed) e.at = Vec3(at[0], at[1], mesh ? at[2] : e.at.z());
    return changed;
  });
  const ElementType type = session.design().elements[static_cast<std::size_t>(sel)].type;
  if (type == ElementType::Regular) {
    elementWidget(session, sel, [](Element& e) {
      float v[2] = {static_cast<float>(e.vector.x()), static_cast<float>(e.vector.y())};
      const bool changed = ImGui::DragFloat2("vector", v, 0.01f);
      if (changed) e.vector = Vec3(v[0], v[1], e.vector.z());
      return changed;
    });
  } else {
    elementWidget(session, sel, [](Element& e) {
      float k = static_cast<float>(e.strength);
      const bool changed = ImGui::DragFloat("strength", &k, 0.01f, 0.01f, 100.0f, "%.3f",
                                            ImGuiSliderFlags_Logarithmic);
      if (changed) e.strength = k;
      return changed;
    });
    elementWidget(session, sel, [](Element& e) {
      float r = static_cast<float>(e.rotation);
      const bool changed = ImGui::SliderAngle("rotation", &r, -180.0f, 180.0f);
      if (changed) e.rotation = r;
      return changed;
    });
    elementWidget(session, sel, [](Element& e) {
      float s[2] = {static_cast<float>(e.scale.x()), static_cast<float>(e.scale.y())};
      const bool changed = ImGui::DragFloat2("scale", s, 0.01f, 0.05f, 20.0f);
      if (changed) e.scale = Vec2(s[0], s[1]);
      return changed;
    });
  }
  if (ImGui::Button("Delete element")) session.dispatch(DeleteElement{sel});
  ImGui::PopID();
}

void editsSection(Session& session) {
  const Design& d = session.design();
  const auto snapshot = session.snapshot();
  if (d.edits.empty()) ImGui::TextDisabled("no edits");
  for (std::size_t i = 0; i < d.edits.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::SmallButton("x")) session.dispatch(RemoveEdit{static_cast<int>(i)});
    ImGui::SameLine();
    const EditRecord* record = snapshot && snapshot->run && i < snapshot->run->report.edits.size()
                                   ? &snapshot->run->report.edits[i]
                                   : nullptr;
    if (!record) {
      ImGui::Text("%zu %s", i, toString(d.edits[i].op));
    } else if (record->ok) {
      ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.45f, 1), "%zu %s: %d vertices changed", i,
                         toString(d.edits[i].op), record->changed_vertices);
    } else {
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%zu %s failed", i, toString(d.edits[i].op));
      ImGui::TextWrapped("%s", record->message.c_str());
    }
    ImGui::PopID();
  }
}

void topologySection(const Session& session) {
  const auto snapshot = session.snapshot();
  if (!snapshot) {
    ImGui::TextDisabled("analysing...");
    return;
  }
  if (!snapshot->run) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "analysis failed");
    ImGui::TextWrapped("%s", snapshot->error.c_str());
    return;
  }
  const FieldTopology& t = snapshot->run->report.topology;
  ImGui::Text("%zu singularities, index sum %d", t.singularities.size(), t.index_sum);
  ImGui::Text("%zu separatrices, %zu periodic orbits", t.separatrices.size(),
              t.periodic_orbits.size());
  if (ImGui::BeginTable(
          "singularities", 3,
          ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp,
          ImVec2(-1, 9 * ImGui::GetTextLineHeightWithSpacing()))) {
    ImGui::TableSetupColumn("#");
    ImGui::TableSetupColumn("type");
    ImGui::TableSetupColumn("position");
    ImGui::TableHeadersRow();
    for (const Singularity& s : t.singularities) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", s.id);
      ImGui::TableNextColumn();
      ImGui::TextColored(textColourOf(singularityColor(s.type)), "%s", toString(s.type));
      ImGui::TableNextColumn();
      if (session.design().domain.kind == Domain::Kind::Mesh)
        ImGui::Text("(%.3f, %.3f, %.3f)", s.position.x(), s.position.y(), s.position.z());
      else
        ImGui::Text("(%.1f, %.1f)", s.position.x(), s.position.y());
    }
    ImGui::EndTable();
  }
}

void toolsSection(Session& session, ToolController& tools, UiState& ui) {
  constexpr Tool kTools[] = {Tool::Select, Tool::Add,    Tool::Rotate,          Tool::Scale,
                             Tool::Delete, Tool::Cancel, Tool::MoveSingularity, Tool::Lasso};
  for (int k = 0; k < 8; ++k) {
    if (k % 2 == 1) ImGui::SameLine(ui.panel_width / 2);
    if (ImGui::RadioButton(toString(kTools[k]), tools.tool() == kTools[k]))
      tools.setTool(kTools[k]);
  }
  switch (tools.tool()) {
    case Tool::Select:
      ImGui::TextDisabled("click an element to select it, drag to move it");
      break;
    case Tool::Add:
      ImGui::SetNextItemWidth(140);
      if (ImGui::Combo("type", &ui.add_type, kTypeNames, 6)) tools.setAddType(kTypes[ui.add_type]);
      ImGui::TextDisabled("click in the view to add one");
      break;
    case Tool::Rotate:
      ImGui::TextDisabled("drag around an element to turn it");
      break;
    case Tool::Scale:
      ImGui::TextDisabled("drag away from an element to grow it");
      break;
    case Tool::Delete:
      ImGui::TextDisabled("click an element to delete it");
      break;
    case Tool::Cancel:
      if (tools.picked().empty()) {
        ImGui::TextDisabled("click two singularities to cancel the pair");
      } else {
        ImGui::TextDisabled("click its partner, or");
        ImGui::SameLine();
        if (ImGui::SmallButton("let the core choose")) tools.cancelWithPartner();
      }
      break;
    case Tool::MoveSingularity:
      ImGui::TextDisabled("drag a singularity to where it should be");
      break;
    case Tool::Lasso:
      ImGui::TextDisabled(tools.lassoClosed() ? "edits apply inside the lasso"
                                              : "draw a closed region; without one the\n"
                                                "rotation and reflection apply everywhere");
      if (ImGui::Button("Smooth") && !tools.smoothRegion() && session.message().empty())
        ui.notice = "draw a lasso first";
      ImGui::SameLine();
      if (ImGui::Button("Clear lasso")) tools.clearLasso();
      ImGui::SetNextItemWidth(150);
      ImGui::SliderAngle("##angle", &ui.rotate_angle, -180.0f, 180.0f);
      ImGui::SameLine();
      if (ImGui::Button("Rotate")) tools.rotateRegion(ui.rotate_angle);
      ImGui::SetNextItemWidth(150);
      ImGui::SliderAngle("##axis", &ui.reflect_axis, -90.0f, 90.0f);
      ImGui::SameLine();
      if (ImGui::Button("Reflect")) tools.reflectRegion(ui.reflect_axis);
      break;
  }
}

void designPanel(Session& session, ToolController& tools, UiState& ui) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + ui.menu_height));
  ImGui::SetNextWindowSize(ImVec2(ui.panel_width, vp->Size.y - ui.menu_height - ui.status_height));
  ImGui::Begin("Design", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(-90);
  if (ImGui::CollapsingHeader("Domain", ImGuiTreeNodeFlags_DefaultOpen)) domainSection(session);
  if (ImGui::CollapsingHeader("Tools", ImGuiTreeNodeFlags_DefaultOpen))
    toolsSection(session, tools, ui);
  if (ImGui::CollapsingHeader("Elements", ImGuiTreeNodeFlags_DefaultOpen))
    elementsSection(session, ui);
  if (ImGui::CollapsingHeader("Edits", ImGuiTreeNodeFlags_DefaultOpen)) editsSection(session);
  if (ImGui::CollapsingHeader("Topology", ImGuiTreeNodeFlags_DefaultOpen)) topologySection(session);
  if (ImGui::CollapsingHeader("Flow")) {
    ImGui::Checkbox("animate", &ui.animate);
    ImGui::SliderFloat("contrast", &ui.flow.contrast, 1.0f, 5.0f);
    ImGui::SliderFloat("step", &ui.flow.step, 0.5f, 6.0f);
    ImGui::SliderFloat("noise", &ui.flow.noise_cell, 1.0f, 8.0f);
    if (session.design().domain.kind == Domain::Kind::Image)
      ImGui::SliderFloat("photo mix", &ui.flow.photo_mix, 0.0f, 1.0f);
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void statusBar(const Session& session, UiState& ui) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() + 6;
  ui.status_height = h;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x, h));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  const auto snapshot = session.snapshot();
  if (!session.message().empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1), "%s", session.message().c_str());
  } else if (!ui.notice.empty()) {
    ImGui::TextUnformatted(ui.notice.c_str());
  } else if (session.analysing()) {
    ImGui::TextDisabled("analysing...");
  } else if (snapshot) {
    ImGui::TextDisabled("field, edits and topology in %.1f ms", snapshot->ms);
  }
  char fps[64];
  std::snprintf(fps, sizeof fps, "%.1f ms/frame", ui.frame_ms);
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(fps).x - 12);
  ImGui::TextDisabled("%s", fps);
  ImGui::End();
}

void restoreModal(Session& session) {
  if (!session.offeredRestore()) return;
  ImGui::OpenPopup("Restore the autosave?");
  if (!ImGui::BeginPopupModal("Restore the autosave?", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::TextUnformatted(
      "The autosave of this document holds changes the document does not have\n"
      "(the studio ended without saving them).");
  if (ImGui::Button("Restore them")) {
    try {
      session.answerRestore(true);
    } catch (const Error&) {
      session.answerRestore(false);  // an unreadable autosave is of no use
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard them")) {
    session.answerRestore(false);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace

/// A path typed into a field, with the folder's design documents to click.
bool pathDialog(const char* title, const char* verb, bool& open, std::string& path,
                bool must_exist) {
  if (open) ImGui::OpenPopup(title);
  open = false;
  bool chosen = false;
  ImGui::SetNextWindowSize(ImVec2(560, 0));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) return false;
  ImGui::SetNextItemWidth(-1);
  const bool enter = ImGui::InputText("##path", &path, ImGuiInputTextFlags_EnterReturnsTrue);
  std::filesystem::path folder(path);
  if (!std::filesystem::is_directory(folder)) folder = folder.parent_path();
  if (folder.empty()) folder = ".";
  if (ImGui::BeginListBox("##files", ImVec2(-1, 10 * ImGui::GetTextLineHeightWithSpacing()))) {
    if (ImGui::Selectable(".."))
      path = (std::filesystem::absolute(folder).parent_path()).string() + "/";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
      const auto name = entry.path().filename().string();
      if (name.empty() || name[0] == '.') continue;
      const bool dir = entry.is_directory(ec);
      if (!dir && entry.path().extension() != ".json") continue;
      if (ImGui::Selectable((name + (dir ? "/" : "")).c_str()))
        path = (entry.path()).string() + (dir ? "/" : "");
    }
    ImGui::EndListBox();
  }
  const bool ok = !path.empty() && !std::filesystem::is_directory(path) &&
                  (!must_exist || std::filesystem::exists(path));
  ImGui::BeginDisabled(!ok);
  if (ImGui::Button(verb) || (enter && ok)) {
    chosen = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return chosen;
}

void fileDialogs(Session& session, UiState& ui) {
  if (pathDialog("Open a design", "Open", ui.open_dialog, ui.dialog_path, true))
    ui.pending_open = ui.dialog_path;
  if (pathDialog("Save the design as", "Save", ui.save_as_dialog, ui.dialog_path, false)) {
    try {
      session.saveAs(ui.dialog_path);
      RecentFiles().add(ui.dialog_path);
      ui.notice = "saved " + ui.dialog_path;
    } catch (const Error& e) {
      ui.notice = std::string("save failed: ") + e.what();
    }
  }
}

/// Opening another document or quitting with unsaved changes asks first.
void confirmations(const Session& session, UiState& ui) {
  if (!ui.pending_open.empty() && !session.dirty()) {
    ui.open_now = ui.pending_open;
    ui.pending_open.clear();
  }
  if (ui.quit_requested && !session.dirty()) ui.quit = true;
  const bool asking = !ui.pending_open.empty() || (ui.quit_requested && !ui.quit);
  if (asking) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::TextUnformatted("The document has changes that are not saved.");
  if (ImGui::Button("Discard them")) {
    discardAutosave(session.file().path());
    if (!ui.pending_open.empty()) {
      ui.open_now = ui.pending_open;
      ui.pending_open.clear();
    } else {
      ui.quit = true;
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    ui.pending_open.clear();
    ui.quit_requested = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawPanels(Session& session, ToolController& tools, UiState& ui) {
  restoreModal(session);
  confirmations(session, ui);
  fileDialogs(session, ui);
  menuBar(session, ui);
  statusBar(session, ui);
  designPanel(session, tools, ui);
}

}  // namespace vfd::studio
