#pragma once
// The preview panes' ImGui windows: a "Previews" menu in the menu bar, and per
// open pane its settings, Render, a progress bar with Cancel while a job runs,
// the newest picture as a texture, and Save picture. The jobs run on the
// panes' workers (preview_panes.hpp); drawing never waits for them.
#include <array>
#include <cstdint>
#include <string>

#include "gl/gl_api.hpp"
#include "vfd/studio/orbit_view.hpp"
#include "vfd/studio/preview_panes.hpp"
#include "vfd/studio/session.hpp"

namespace vfd::studio {

class PreviewWindows {
 public:
  PreviewWindows() = default;
  ~PreviewWindows();
  PreviewWindows(const PreviewWindows&) = delete;
  PreviewWindows& operator=(const PreviewWindows&) = delete;

  /// Draws the menu and the open panes for this frame. `orbit` is the mesh
  /// view's camera (null on planes); `notice` receives the status-bar line of
  /// a saved picture. `view_width` is the window's width.
  void draw(PreviewPanes& panes, const Session& session, const OrbitView* orbit, float view_width,
            std::string& notice);

 private:
  struct Shown {
    GLuint texture = 0;
    std::uint64_t job = 0;
    int width = 0, height = 0;
    bool use_view = true;      // hatching/texsynth on a mesh: the window's camera
    bool auto_update = false;  // render again when the document changes
    std::uint64_t requested_revision = 0;
    std::string photo_text, exemplar_text;
    bool texts_loaded = false;
  };
  void drawPane(PreviewKind kind, PreviewPanes& panes, const Session& session,
                const OrbitView* orbit, float view_width, std::string& notice);
  void upload(Shown& shown, const PreviewStatus& status);
  std::array<Shown, 3> shown_{};
};

}  // namespace vfd::studio
