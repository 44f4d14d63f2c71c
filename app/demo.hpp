#pragma once
// `vfd demo` runs a list of steps, each the main job of one part of the
// product on the bundled samples, and writes a gallery (index.html) of what
// they made. A module adds its step from its own file (a name of its own: the
// sources of a module may be compiled as one unit):
//   [[maybe_unused]] const bool paint_registered = vfd::cli::registerDemoStep(
//       {"paint", 20, [](const DemoContext& ctx) { ...; return std::vector<GalleryItem>{...}; }});
// A step writes its files into ctx.out_dir (atomically) and returns gallery
// entries naming them relative to that folder. It throws on failure.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "vfd/images/image.hpp"

namespace vfd::cli {

struct DemoContext {
  /// Folder the demo writes into (exists).
  std::filesystem::path out_dir;
  /// Root of the bundled samples: <root>/images/samples, <root>/meshes.
  std::filesystem::path samples_root;
  const CommonOptions* common = nullptr;
  /// Progress of this step in [0, 1].
  ProgressFn progress;
};

struct GalleryItem {
  std::string title;
  std::string description;
  /// Files the entry shows (pictures inline, others as links), relative to out_dir.
  std::vector<std::string> files;
};

struct DemoStep {
  std::string name;
  /// Position in the demo (smaller first).
  int order = 100;
  std::function<std::vector<GalleryItem>(const DemoContext&)> run;
};

/// Two pictures next to each other with a white gutter (the channels both have).
Image sideBySide(const Image& a, const Image& b, int gutter);

/// Adds a step to the demo. Returns true (for namespace-scope initialisers).
bool registerDemoStep(DemoStep step);

}  // namespace vfd::cli
