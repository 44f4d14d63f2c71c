// vfd studio [DESIGN.json] [--screenshot OUT.png [--frames N]] [--size WxH] [--no-flow]
//            [--restore-autosave ask|yes|no] [--view AZ,EL[,DIST]] [--stats]
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "design_run.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/studio/autosave.hpp"
#include "vfd/studio/recent_files.hpp"
#include "vfd/studio/script.hpp"
#include "vfd/studio/session.hpp"
#include "vfd/studio/studio_window.hpp"

namespace vfd::cli {
namespace {

enum class Restore { Ask, Yes, No };

struct StudioArgs {
  fs::path design;
  fs::path screenshot;
  int frames = 60;
  std::string size = "1280x800";
  bool no_flow = false;
  bool stats = false;
  Restore restore = Restore::Ask;
  fs::path script;
  std::string view;
};

/// "WxH" with both in 64..8192. Throws InvalidInputError naming --size.
void parseSize(const std::string& text, studio::WindowOptions& options) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 64 ||
      h < 64 || w > 8192 || h > 8192)
    throw InvalidInputError("--size: \"" + text +
                            "\" is not WIDTHxHEIGHT with both in 64..8192 pixels");
  options.width = w;
  options.height = h;
}

Action setupStudio(CLI::App& sub, const CommonOptions& common) {
  auto args = std::make_shared<StudioArgs>();
  sub.add_option("DESIGN", args->design,
                 "Design document to open (JSON, as `vfd design` reads); none: an empty plane");
  sub.add_option("--screenshot", args->screenshot,
                 "Render --frames frames off screen, write the last one (PNG) and exit");
  sub.add_option("--frames", args->frames, "Frames rendered before the screenshot")
      ->check(CLI::Range(1, 100000))
      ->default_str("60");
  sub.add_option("--size", args->size, "Window and screenshot size WIDTHxHEIGHT")
      ->default_str("1280x800");
  sub.add_flag("--no-flow", args->no_flow, "Start with the flow animation off (flat domain)");
  const std::map<std::string, Restore> restores = {
      {"ask", Restore::Ask}, {"yes", Restore::Yes}, {"no", Restore::No}};
  sub.add_option("--restore-autosave", args->restore,
                 "When an autosave holds changes the document lacks (after a crash): ask in "
                 "the window, restore them, or discard them")
      ->transform(CLI::CheckedTransformer(restores, CLI::ignore_case))
      ->default_str("ask");
  sub.add_option("--script", args->script,
                 "Run these steps (JSON, README) through the tools once the window is laid out");
  sub.add_option("--view", args->view, kViewHelp);
  sub.add_flag("--stats", args->stats,
               "Print the frame statistics on exit (frames, median and p95 frame time, fps)");
  sub.footer(
      "Opens a window where the design's field is drawn as animated flow (IBFV on the GPU)\n"
      "with its singularities and separatrices, updated as the design changes. Needs a\n"
      "display (OpenGL 3.3); without one, run it under xvfb-run -a -s \"-screen 0 1280x1024x24\".\n"
      "Every change is written to an autosave file beside the document\n"
      "(.NAME.autosave.json), removed when the document is saved.");
  return [args, &common] {
    studio::WindowOptions options;
    parseSize(args->size, options);
    options.frames = args->frames;
    options.flow = !args->no_flow;
    options.stats = args->stats;
    options.seed = static_cast<std::uint32_t>(common.seed);
    options.screenshot = args->screenshot;
    if (!args->view.empty()) options.view = parseView(args->view);
    // Everything about the input is checked before a window library is touched.
    Design design;
    if (!args->design.empty()) design = loadDesignInput(args->design);
    if (!args->screenshot.empty()) {
      std::string ext = args->screenshot.extension().string();
      for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (ext != ".png")
        throw InvalidInputError(args->screenshot.string() + ": a screenshot is written as .png");
      checkOutputs({args->screenshot},
                   {args->design, args->design.empty() ? fs::path() : design.resolvedPath()});
    }
    if (!args->script.empty()) {
      options.script = withFile(args->script, {}, [&] { return studio::loadScript(args->script); });
      options.script_folder = args->script.parent_path();
    }
    studio::SessionOptions session_options;
    session_options.threads = common.threads;
    studio::Session session(design, args->design, session_options);
    if (const auto pending = studio::pendingRestore(args->design, session.text())) {
      if (args->restore == Restore::Yes) {
        withFile(studio::autosavePath(args->design), {}, [&] { session.restore(*pending); });
      } else if (args->restore == Restore::No) {
        studio::discardAutosave(args->design);
      } else {
        session.offerRestore(*pending);
      }
    }
    if (!args->design.empty()) studio::RecentFiles().add(args->design);
    studio::runStudio(session, options);
  };
}

[[maybe_unused]] const bool studio_registered = registerCommand(
    {"studio", "Design fields interactively: live flow, topology and edits (window)", 50,
     setupStudio});

}  // namespace
}  // namespace vfd::cli
