#include "gl/preview_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <imgui.h>

#include "gl/gl_program.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/painterly/style.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;

namespace {

constexpr PreviewKind kPreviewKinds[3] = {PreviewKind::Paint, PreviewKind::Hatch,
                                          PreviewKind::Texsynth};

const char* previewTitle(PreviewKind kind) {
  switch (kind) {
    case PreviewKind::Paint:
      return "Painterly preview";
    case PreviewKind::Hatch:
      return "Hatching preview";
    case PreviewKind::Texsynth:
      return "Texture synthesis preview";
  }
  return "Preview";
}

bool inputPath(const char* label, std::string& text) {
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer, "%s", text.c_str());
  if (!ImGui::InputText(label, buffer, sizeof buffer)) return false;
  text = buffer;
  return true;
}

}  // namespace

PreviewWindows::~PreviewWindows() {
  for (Shown& s : shown_)
    if (s.texture != 0) glDeleteTextures(1, &s.texture);
}

void PreviewWindows::upload(Shown& shown, const PreviewStatus& status) {
  if (!status.image || status.image_job == shown.job) return;
  const Image& image = *status.image;
  std::vector<unsigned char> rgba(static_cast<std::size_t>(image.width) * image.height * 4, 255);
  const int c = image.channels;
  for (std::size_t p = 0; p < static_cast<std::size_t>(image.width) * image.height; ++p)
    for (int k = 0; k < (c == 2 || c == 4 ? 4 : 3); ++k) {
      const int from = c <= 2 ? (k == 3 ? 1 : 0) : k;
      rgba[p * 4 + k] = static_cast<unsigned char>(
          std::lround(std::clamp(image.pixels[p * c + from], 0.0f, 1.0f) * 255.0f));
    }
  if (shown.texture != 0) glDeleteTextures(1, &shown.texture);
  shown.texture = makeTexture(GL_RGBA8, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                              rgba.data(), GL_LINEAR);
  shown.job = status.image_job;
  shown.width = image.width;
  shown.height = image.height;
}

void PreviewWindows::draw(PreviewPanes& panes, const Session& session, const OrbitView* orbit,
                          float view_width, std::string& notice) {
  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("Previews")) {
      for (PreviewKind kind : kPreviewKinds) {
        bool& open = panes.open(kind);
        if (ImGui::MenuItem(toString(kind), nullptr, open)) {
          if (open)
            open = false;
          else if (panes.worker(kind).status().job == 0)
            panes.render(kind, session.snapshot().get());  // first opening: render at once
          else
            open = true;
        }
      }
      ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
  }
  for (PreviewKind kind : kPreviewKinds)
    if (panes.open(kind)) drawPane(kind, panes, session, orbit, view_width, notice);
}

void PreviewWindows::drawPane(PreviewKind kind, PreviewPanes& panes, const Session& session,
                              const OrbitView* orbit, float view_width, std::string& notice) {
  Shown& shown = shown_[PreviewPanes::index(kind)];
  PreviewSettings& s = panes.settings(kind);
  PreviewWorker& worker = panes.worker(kind);
  const int k = static_cast<int>(PreviewPanes::index(kind));
  ImGui::SetNextWindowPos(ImVec2(view_width - 440.0f - 24.0f * k, 36.0f + 24.0f * k),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420.0f, 560.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(1.0f);  // the picture, not the flow behind it
  bool& open = panes.open(kind);
  if (!ImGui::Begin(previewTitle(kind), &open)) {
    ImGui::End();
    return;
  }
  ImGui::PushID(k);
  const Domain::Kind domain = session.design().domain.kind;
  const bool mesh = domain == Domain::Kind::Mesh;
  if (!shown.texts_loaded) {
    shown.photo_text = s.photo.string();
    shown.exemplar_text = s.exemplar.string();
    shown.texts_loaded = true;
  }
  bool can_render = true;
  switch (kind) {
    case PreviewKind::Paint: {
      if (mesh) {
        ImGui::TextWrapped("Painterly rendering paints a photo; this design's domain is a mesh.");
        can_render = false;
        break;
      }
      const auto& names = painterly::styleNames();
      if (ImGui::BeginCombo("style", s.style.c_str())) {
        for (const std::string& n : names)
          if (ImGui::Selectable(n.c_str(), n == s.style)) s.style = n;
        ImGui::EndCombo();
      }
      if (domain == Domain::Kind::Image) {
        ImGui::TextWrapped("photo: the design's (%s)",
                           session.design().resolvedPath().filename().string().c_str());
      } else {
        if (inputPath("photo", shown.photo_text)) s.photo = shown.photo_text;
        ImGui::TextDisabled("cropped about its centre to the plane's aspect");
      }
      break;
    }
    case PreviewKind::Hatch: {
      ImGui::InputInt2("size", &s.width);
      int preset = static_cast<int>(s.preset);
      const char* presets[] = {"pencil", "ink", "charcoal"};
      if (ImGui::Combo("preset", &preset, presets, 3)) s.preset = static_cast<HatchPreset>(preset);
      ImGui::Checkbox("cross-hatch", &s.cross);
      ImGui::InputInt("steps", &s.steps);
      if (mesh) ImGui::Checkbox("the view's angles and distance", &shown.use_view);
      break;
    }
    case PreviewKind::Texsynth: {
      ImGui::InputInt2(mesh ? "render size" : "size", &s.width);
      if (inputPath("exemplar", shown.exemplar_text)) s.exemplar = shown.exemplar_text;
      ImGui::TextDisabled("empty: generated stripes");
      if (mesh) {
        ImGui::InputInt("points", &s.points);
        ImGui::Checkbox("the view's angles and distance", &shown.use_view);
      }
      break;
    }
  }
  int seed = static_cast<int>(s.seed);
  if (ImGui::InputInt("seed", &seed)) s.seed = static_cast<std::uint64_t>(std::max(seed, 0));
  s.width = std::clamp(s.width, 16, 4096);
  s.height = std::clamp(s.height, 16, 4096);
  s.steps = std::clamp(s.steps, 1, 1024);
  s.points = std::clamp(s.points, 100, 1000000);
  if (mesh && orbit && shown.use_view && kind != PreviewKind::Paint)
    s.camera = CameraOptions{.azimuth = orbit->azimuth(),
                             .elevation = orbit->elevation(),
                             .distance = orbit->distance()};
  else
    s.camera.reset();

  const auto snapshot = session.snapshot();
  PreviewStatus status = worker.status();
  const bool busy = status.state == PreviewState::Running || status.state == PreviewState::Queued;
  if (can_render) {
    if (ImGui::Button("Render")) {
      panes.render(kind, snapshot.get());
      shown.requested_revision = snapshot ? snapshot->revision : 0;
    }
    ImGui::SameLine();
    ImGui::Checkbox("update on change", &shown.auto_update);
    if (shown.auto_update && snapshot && snapshot->run && !busy &&
        snapshot->revision != shown.requested_revision) {
      panes.render(kind, snapshot.get());
      shown.requested_revision = snapshot->revision;
    }
  }
  status = worker.status();
  if (status.state == PreviewState::Running || status.state == PreviewState::Queued) {
    char label[96];
    std::snprintf(label, sizeof label, "%s %.0f%%", status.stage.c_str(), 100.0 * status.fraction);
    ImGui::ProgressBar(static_cast<float>(status.fraction), ImVec2(-90.0f, 0.0f), label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) worker.cancel();
  } else if (status.state == PreviewState::Cancelled) {
    ImGui::TextUnformatted("cancelled");
  } else if (status.state == PreviewState::Failed) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 110, 255));
    ImGui::TextWrapped("%s", status.error.c_str());
    ImGui::PopStyleColor();
  }
  if (!panes.message(kind).empty()) ImGui::TextWrapped("%s", panes.message(kind).c_str());

  upload(shown, status);
  if (shown.texture != 0 && status.image) {
    const bool outdated = status.image_revision != session.revision();
    ImGui::Text("%dx%d, revision %llu%s, %.0f ms", shown.width, shown.height,
                static_cast<unsigned long long>(status.image_revision),
                outdated ? " (the design has changed)" : "", status.image_ms);
    if (ImGui::Button("Save picture")) {
      const char* tag = kind == PreviewKind::Paint   ? "painterly"
                        : kind == PreviewKind::Hatch ? "hatching"
                                                     : "texsynth";
      const fs::path name = session.file().picturePath(tag);
      try {
        writeImage(name, *status.image);
        notice = "preview saved: " + name.string();
      } catch (const Error& e) {
        notice = e.what();
      }
    }
    // 1:1 when it fits, else scaled to the pane's width.
    const float avail = std::max(32.0f, ImGui::GetContentRegionAvail().x);
    const float scale = std::min(1.0f, avail / static_cast<float>(shown.width));
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(shown.texture)),
                 ImVec2(std::floor(shown.width * scale), std::floor(shown.height * scale)));
  }
  ImGui::PopID();
  ImGui::End();
}

}  // namespace vfd::studio
