#pragma once
// The studio's window (implemented by vfd_studio_gl: GLFW, Dear ImGui and
// OpenGL 3.3 core). This header names no GL type, so `vfd studio` parses its
// options and loads the document before any window library is touched.
#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "vfd/render/rasterizer.hpp"
#include "vfd/studio/session.hpp"

namespace vfd::studio {

struct WindowOptions {
  /// Size of the window and of screenshots, in pixels.
  int width = 1280;
  int height = 800;
  /// Non-empty: render `frames` frames off screen (the analysis of the
  /// document is awaited before the first), write the last one here as PNG
  /// and return.
  std::filesystem::path screenshot;
  int frames = 60;
  /// Animate the flow texture (off: the domain is drawn flat grey).
  bool flow = true;
  /// Seed of the flow's noise: the same seed and frame count give the same picture.
  std::uint32_t seed = 1;
  /// Mesh domains: the camera the view starts from (and "fit" returns to).
  CameraOptions view;
  /// Print the frame statistics on stdout when the window closes:
  /// "frames N, median frame X ms, p95 Y ms, Z fps".
  bool stats = false;
  /// Steps to run once the view is laid out (script.hpp; null: none), and
  /// the folder their relative paths resolve against.
  nlohmann::json script;
  std::filesystem::path script_folder;
};

/// Opens the window on the session and runs until it is closed (or, with a
/// screenshot, until it is written). Throws Error when no window can be opened
/// (no display: the message says to run under xvfb-run) or the GL context
/// lacks OpenGL 3.3; IoError when the screenshot cannot be written.
void runStudio(Session& session, const WindowOptions& options);

}  // namespace vfd::studio
