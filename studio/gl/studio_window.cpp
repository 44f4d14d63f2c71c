#include "vfd/studio/studio_window.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "gl/flow_renderer.hpp"
#include "gl/gl_api.hpp"
#include "gl/mesh_renderer.hpp"
#include "gl/overlay.hpp"
#include "gl/panels.hpp"
#include "gl/preview_window.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/studio/mesh_view.hpp"
#include "vfd/studio/orbit_view.hpp"
#include "vfd/studio/recent_files.hpp"
#include "vfd/studio/script.hpp"
#include "vfd/studio/tools.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;

namespace {

std::string glfw_error;  // the last GLFW error, for the message of a failed start

void onGlfwError(int, const char* description) {
  glfw_error = description;
}

/// GLFW and the window, released in reverse order whatever happens.
class Window {
 public:
  Window(int width, int height, bool visible) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
      throw Error("studio: cannot open a window: " + glfw_error +
                  " (is DISPLAY set? without a display run it under xvfb-run -a -s \"-screen 0 "
                  "1280x1024x24\")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(width, height, "vfd studio", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw Error("studio: cannot create an OpenGL 3.3 core window: " + glfw_error);
    }
    glfwMakeContextCurrent(window_);
  }
  ~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

/// Dear ImGui's context and backends.
class Gui {
 public:
  explicit Gui(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (fs::exists(font)) io.Fonts->AddFontFromFileTTF(font, 15.0f);
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.ItemSpacing = ImVec2(8, 5);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~Gui() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  Gui(const Gui&) = delete;
  Gui& operator=(const Gui&) = delete;
};

/// The frame is drawn into this colour buffer at the requested size, then
/// shown; screenshots read it, so they have exactly that size.
class FrameTarget {
 public:
  FrameTarget() { glGenFramebuffers(1, &fbo_); }
  ~FrameTarget() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &colour_);
  }
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;
  void resize(int w, int h) {
    if (w == width_ && h == height_) return;
    width_ = w;
    height_ = h;
    glDeleteRenderbuffers(1, &colour_);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("studio: the frame buffer is incomplete");
  }
  void bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
  }
  void show(int window_w, int window_h) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, window_w, window_h, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  /// The frame as an sRGB RGB image, top row first.
  Image read() const {
    std::vector<unsigned char> rgba(static_cast<std::size_t>(width_) * height_ * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image image(width_, height_, 3);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        for (int c = 0; c < 3; ++c)
          image.at(x, y, c) =
              rgba[(static_cast<std::size_t>(height_ - 1 - y) * width_ + x) * 4 + c] / 255.0f;
    return image;
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GLuint fbo_ = 0, colour_ = 0;
  int width_ = 0, height_ = 0;
};

Vec2 domainSize(const Session& session, const Image& photo) {
  const Design& d = session.design();
  if (d.domain.kind == Domain::Kind::Image) return Vec2(photo.width, photo.height);
  return d.domain.size;
}

/// Mouse and keys on the view (when ImGui does not want them). The left
/// button belongs to the tools: each GLFW event becomes one ToolController call.
struct ViewInput {
  bool tool_down = false;
  bool panning = false;
  bool orbiting = false;
  Vec2 last = Vec2::Zero();

  /// Plane and photo: the left button is the tools', the right or middle
  /// one pans, the wheel zooms about the cursor.
  void planeMouse(ToolController& tools, PlaneView& view) {
    ImGuiIO& io = ImGui::GetIO();
    const Vec2 mouse(io.MousePos.x, io.MousePos.y);
    if (!io.WantCaptureMouse) {
      if (io.MouseWheel != 0.0f) view.zoom(std::pow(1.15, io.MouseWheel), mouse);
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        tool_down = true;
        tools.pointerDown(mouse, view);
      }
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
          ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
        panning = true;
        last = mouse;
      }
    }
    if (tool_down) {
      if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) tools.pointerMove(mouse, view);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        tool_down = false;
        tools.pointerUp(mouse, view);
      }
    }
    if (panning) {
      view.pan(mouse - last);
      last = mouse;
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
          !ImGui::IsMouseDown(ImGuiMouseButton_Middle))
        panning = false;
    }
  }

  /// Mesh: the left button belongs to the tools as on a plane, except that
  /// a Select drag that grabs no element orbits; a right drag orbits, with
  /// shift (or a middle drag) it pans; the wheel zooms about the point under
  /// the cursor.
  void meshMouse(ToolController& tools, OrbitView& orbit, const MeshView& view) {
    ImGuiIO& io = ImGui::GetIO();
    const Vec2 mouse(io.MousePos.x, io.MousePos.y);
    if (!io.WantCaptureMouse) {
      if (io.MouseWheel != 0.0f) orbit.zoom(std::pow(1.15, io.MouseWheel), mouse);
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (io.KeyShift) {
          panning = true;
        } else {
          tool_down = true;
          tools.pointerDown(mouse, view);
          orbiting = tools.tool() == Tool::Select && !tools.grabbing();
        }
        last = mouse;
      }
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        (io.KeyShift ? panning : orbiting) = true;
        last = mouse;
      }
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
        panning = true;
        last = mouse;
      }
    }
    if (tool_down && !orbiting) {
      if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) tools.pointerMove(mouse, view);
    }
    if (tool_down && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      tool_down = false;
      tools.pointerUp(mouse, view);
    }
    if (orbiting || panning) {
      const Vec2 delta = mouse - last;
      if (panning)
        orbit.pan(delta);
      else
        orbit.orbit(delta);
      last = mouse;
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
          !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
          !ImGui::IsMouseDown(ImGuiMouseButton_Middle))
        orbiting = panning = false;
    }
  }

  void keys(Session& session, ToolController& tools, UiState& ui) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return;
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) {
      if (shift)
        session.redo();
      else
        session.undo();
    }
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) session.redo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Q)) ui.quit_requested = true;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S)) {
      if (shift || session.file().untitled()) {
        ui.save_as_dialog = true;
        ui.dialog_path = session.file().untitled() ? (fs::current_path() / "untitled.json").string()
                                                   : session.file().path().string();
      } else {
        try {
          session.save();
          ui.notice = "saved " + session.file().path().string();
        } catch (const Error& e) {
          ui.notice = std::string("save failed: ") + e.what();
        }
      }
    }
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O)) {
      ui.open_dialog = true;
      ui.dialog_path = session.file().untitled() ? fs::current_path().string() + "/"
                                                 : session.file().path().string();
    }
    if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F)) ui.fit_view = true;
    if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_SPACE)) ui.animate = !ui.animate;
    if (ImGui::IsKeyPressed(GLFW_KEY_F12)) ui.screenshot = true;
    if (ImGui::IsKeyPressed(GLFW_KEY_ENTER)) tools.cancelWithPartner();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
      tools.setTool(tools.tool());  // drops the picked singularities
      tools.clearLasso();
    }
    if ((ImGui::IsKeyPressed(GLFW_KEY_DELETE) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE)) &&
        session.selectedElement() >= 0)
      session.dispatch(DeleteElement{session.selectedElement()});
  }
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

void runStudio(Session& session, const WindowOptions& options) {
  ToolController tools(session);
  if (options.width < 64 || options.height < 64 || options.width > 8192 || options.height > 8192)
    throw InvalidInputError("studio: the window size must lie in 64..8192 pixels");
  Image photo;
  if (session.design().domain.kind == Domain::Kind::Image)
    photo = readImage(session.design().resolvedPath());

  const bool scripted = !options.screenshot.empty();
  Window window(options.width, options.height, !scripted);
  glfwSwapInterval(scripted ? 0 : 1);
  Gui gui(window.get());
  FrameTarget target;
  FlowRenderer flow;
  flow.setPhoto(photo);
  UiState ui;
  ui.animate = options.flow;
  ui.flow.seed = options.seed;
  PlaneView view;
  MeshRenderer mesh_view;
  OrbitView orbit;
  const Mesh* shown_mesh = nullptr;    // the mesh the mesh view holds
  std::optional<MeshView> mesh_tools;  // the tools' view of it
  std::uint64_t overlay_revision = 0;
  int overlay_selected = -2;
  OverlayOptions overlay_options;
  ViewInput input;
  PreviewPanes previews;
  PreviewWindows preview_windows;
  bool fitted = false;
  std::uint64_t shown_revision = 0;
  std::string title;
  Vec2 domain = Vec2::Zero();
  std::vector<double> frame_ms;
  const int frames = scripted ? std::max(1, options.frames) : 0;
  // The topology is in the first frame of a scripted run.
  if (scripted) session.waitIdle();

  for (int frame = 0;; ++frame) {
    const auto start = std::chrono::steady_clock::now();
    glfwPollEvents();
    if (glfwWindowShouldClose(window.get())) {
      glfwSetWindowShouldClose(window.get(), GLFW_FALSE);
      ui.quit_requested = true;  // asks first when there are unsaved changes
    }
    if (ui.quit) break;
    if (!ui.open_now.empty()) {
      const std::string path = std::exchange(ui.open_now, {});
      try {
        Session opened = Session::open(path, session.options());
        Image opened_photo;
        if (opened.design().domain.kind == Domain::Kind::Image)
          opened_photo = readImage(opened.design().resolvedPath());
        session = std::move(opened);
        photo = std::move(opened_photo);
        flow.setPhoto(photo);
        domain = Vec2::Zero();  // refit, new flow texture
        shown_mesh = nullptr;
        mesh_tools.reset();
        shown_revision = 0;
        tools.setTool(Tool::Select);
        tools.clearLasso();
        RecentFiles().add(path);
        ui.notice = "opened " + path;
      } catch (const Error& e) {
        ui.notice = std::string("cannot open: ") + e.what();
      }
    }
    int w = options.width, h = options.height;
    if (!scripted) glfwGetFramebufferSize(window.get(), &w, &h);
    w = std::max(w, 1);
    h = std::max(h, 1);
    target.resize(w, h);

    const auto snapshot = session.snapshot();
    const Vec2 size = domainSize(session, photo);
    if (session.design().domain.kind != Domain::Kind::Mesh && size != domain) {
      // F gets about one texel per window pixel of the fitted domain: the
      // streaks are as sharp as the screen, and the advection costs no more.
      domain = size;
      const double fit_scale = std::min((w - ui.panel_width) / size.x(), h / size.y());
      const int texels =
          std::clamp(static_cast<int>(0.9 * fit_scale * std::max(size.x(), size.y())), 256, 1024);
      flow.setDomain(size, texels);
      fitted = false;
      shown_revision = 0;
    }
    const bool mesh_domain = session.design().domain.kind == Domain::Kind::Mesh;
    if (!mesh_domain && snapshot && snapshot->revision != shown_revision &&
        !snapshot->grid.data.empty()) {
      flow.setField(snapshot->grid, snapshot->grid_median);
      shown_revision = snapshot->revision;
    }
    if (mesh_domain && snapshot && snapshot->run && snapshot->revision != shown_revision) {
      const DesignedField& designed = snapshot->run->designed;
      if (designed.mesh.get() != shown_mesh) {
        mesh_view.setMesh(*designed.mesh);
        shown_mesh = designed.mesh.get();
        mesh_tools.emplace(orbit, designed.mesh);
        fitted = false;
      }
      mesh_view.setField(designed.field);
      shown_revision = snapshot->revision;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (scripted) {  // a hidden window: lay out for the frame's size
      io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
      io.DisplayFramebufferScale = ImVec2(1, 1);
    }
    ImGui::NewFrame();
    drawPanels(session, tools, ui);
    preview_windows.draw(previews, session, mesh_domain ? &orbit : nullptr, static_cast<float>(w),
                         ui.notice);
    const Vec2 view_origin(ui.panel_width, ui.menu_height);
    const Vec2 view_size(std::max(1.0, w - view_origin.x()),
                         std::max(1.0, h - view_origin.y() - ui.status_height));
    orbit.setViewport(view_origin, view_size);
    if (!fitted || ui.fit_view) {
      if (!mesh_domain) {
        view.fit(domain, view_origin, view_size);
        fitted = true;
      } else if (shown_mesh) {
        orbit.fit(*shown_mesh, options.view);
        fitted = true;
      }
      ui.fit_view = false;
    }
    const ToolView* tool_view = nullptr;
    if (!mesh_domain)
      tool_view = &view;
    else if (mesh_tools)
      tool_view = &*mesh_tools;
    if (frame == 1 && !options.script.is_null() && tool_view) {  // laid out: run the script
      runScript(options.script, session, tools, *tool_view, options.script_folder, &previews);
      session.waitIdle();
    }
    if (!mesh_domain)
      input.planeMouse(tools, view);
    else if (mesh_tools)
      input.meshMouse(tools, orbit, *mesh_tools);
    input.keys(session, tools, ui);
    ui.overlay.selected = session.selectedElement();
    if (mesh_domain &&
        (shown_revision != overlay_revision || ui.overlay.selected != overlay_selected ||
         ui.overlay.elements != overlay_options.elements ||
         ui.overlay.singularities != overlay_options.singularities ||
         ui.overlay.separatrices != overlay_options.separatrices)) {
      // The snapshot shown may lag the document while the worker runs: the
      // elements come from the document, the topology from the snapshot.
      mesh_view.setOverlay(meshOverlay(session.design(), snapshot.get(), ui.overlay));
      overlay_revision = shown_revision;
      overlay_selected = ui.overlay.selected;
      overlay_options = ui.overlay;
    }
    ImDrawList& background = *ImGui::GetBackgroundDrawList();
    background.PushClipRect(
        ImVec2(static_cast<float>(view_origin.x()), static_cast<float>(view_origin.y())),
        ImVec2(static_cast<float>(view_origin.x() + view_size.x()),
               static_cast<float>(view_origin.y() + view_size.y())));
    if (!mesh_domain) drawOverlay(background, view, session.design(), snapshot.get(), ui.overlay);
    if (tool_view) drawToolOverlay(background, *tool_view, tools);
    background.PopClipRect();
    ImGui::Render();

    if (mesh_domain && shown_mesh) {
      Camera camera = orbit.camera();
      mesh_view.render(camera, frame, ui.animate, ui.flow);
    } else if (!mesh_domain && ui.animate) {
      flow.advance(frame, ui.flow);
    }
    target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.13f, 0.14f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (mesh_domain)
      mesh_view.draw(view_origin, h, ui.flow);
    else
      flow.draw(view, Vec2(w, h), ui.animate, ui.flow);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (ui.screenshot) {
      ui.screenshot = false;
      const std::string name = session.file().picturePath().string();
      try {
        writeImage(name, target.read());
        ui.notice = "screenshot: " + name;
      } catch (const Error& e) {
        ui.notice = e.what();
      }
    }
    if (scripted && frame + 1 >= frames) {
      writeImage(options.screenshot, target.read());
      break;
    }
    if (!scripted) {
      int ww = 0, wh = 0;
      glfwGetFramebufferSize(window.get(), &ww, &wh);
      target.show(ww, wh);
      glfwSwapBuffers(window.get());
      const std::string t = session.windowTitle();
      if (t != title) glfwSetWindowTitle(window.get(), (title = t).c_str());
    } else {
      glFinish();  // frame times include the GPU's work
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    frame_ms.push_back(ms);
    ui.frame_ms = ui.frame_ms == 0.0 ? ms : 0.9 * ui.frame_ms + 0.1 * ms;
  }
  if (options.stats) {
    const double median = percentile(frame_ms, 0.5);
    std::printf("frames %zu, median frame %.2f ms, p95 %.2f ms, %.1f fps\n", frame_ms.size(),
                median, percentile(frame_ms, 0.95), median > 0 ? 1000.0 / median : 0.0);
  }
}

}  // namespace vfd::studio
