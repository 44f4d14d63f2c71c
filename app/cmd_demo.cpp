// vfd demo [-o DIR]: the main job on the bundled samples, with a gallery.
// Steps register themselves (demo.hpp): the design steps are in demo_design.cpp.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "demo.hpp"
#include "design_run.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/utilities/atomic_file.hpp"

namespace vfd::cli {
namespace {

std::vector<DemoStep>& demoSteps() {
  static std::vector<DemoStep> steps;
  return steps;
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string galleryHtml(const std::vector<GalleryItem>& items) {
  std::ostringstream h;
  h << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>vfd demo</title>\n"
       "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}"
       "img{max-width:512px;border:1px solid #ccc}section{margin-bottom:2em}</style>"
       "</head><body>\n<h1>vfd demo</h1>\n";
  for (const auto& item : items) {
    h << "<section><h2>" << htmlEscape(item.title) << "</h2>\n<p>" << htmlEscape(item.description)
      << "</p>\n<ul>\n";
    for (const auto& f : item.files) {
      const bool image = f.size() > 4 && (f.ends_with(".png") || f.ends_with(".jpg"));
      h << "<li><a href=\"" << htmlEscape(f) << "\">" << htmlEscape(f) << "</a>";
      if (image) h << "<br><img src=\"" << htmlEscape(f) << "\" alt=\"" << htmlEscape(f) << "\">";
      h << "</li>\n";
    }
    h << "</ul></section>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

Action setupDemo(CLI::App& sub, const CommonOptions& common) {
  auto dir = std::make_shared<fs::path>("demo-out");
  auto samples = std::make_shared<fs::path>(VFD_SAMPLES_ROOT);
  sub.add_option("-o,--output", *dir, "Folder for the results and the gallery (index.html)")
      ->capture_default_str();
  sub.add_option("--samples", *samples, "Root of the bundled samples (images/samples, meshes)")
      ->capture_default_str();
  sub.footer("Runs the main job of every part of vfd on the bundled samples and writes a gallery.");
  return [dir, samples, &common] {
    std::error_code ec;
    fs::create_directories(*dir, ec);
    if (ec || !fs::is_directory(*dir))
      throw IoError(dir->string() + ": cannot create the folder (" + ec.message() + ")");
    std::vector<DemoStep> steps = demoSteps();
    std::stable_sort(steps.begin(), steps.end(),
                     [](const DemoStep& a, const DemoStep& b) { return a.order < b.order; });
    std::vector<GalleryItem> gallery;
    ProgressBar bar(common.quiet);
    const ProgressFn progress = bar.callback();
    for (size_t i = 0; i < steps.size(); ++i) {
      DemoContext ctx;
      ctx.out_dir = *dir;
      ctx.samples_root = *samples;
      ctx.common = &common;
      const double from = double(i) / steps.size(), to = double(i + 1) / steps.size();
      const std::string name = steps[i].name;
      ctx.progress = [progress, from, to, name](double f, const std::string&) {
        progress(from + (to - from) * f, name);
      };
      for (auto& item : steps[i].run(ctx)) gallery.push_back(std::move(item));
    }
    const fs::path index = *dir / "index.html";
    writeTextAtomically(index, galleryHtml(gallery));
    bar.finish();
    if (!common.quiet) {
      for (const auto& item : gallery) std::cout << item.title << ": " << item.description << "\n";
      std::cout << "gallery: " << index.string() << "\n";
    }
  };
}

}  // namespace

bool registerDemoStep(DemoStep step) {
  demoSteps().push_back(std::move(step));
  return true;
}

Image sideBySide(const Image& a, const Image& b, int gutter) {
  const int c = std::min(a.channels, b.channels);
  Image out(a.width + gutter + b.width, std::max(a.height, b.height), c, a.encoding);
  std::fill(out.pixels.begin(), out.pixels.end(), 1.0f);
  const auto blit = [&](const Image& s, int x0) {
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x)
        for (int k = 0; k < c; ++k) out.at(x0 + x, y, k) = s.at(x, y, k);
  };
  blit(a, 0);
  blit(b, a.width + gutter);
  return out;
}

namespace {

[[maybe_unused]] const bool demo_registered = registerCommand(
    {"demo", "Run the main job on the bundled samples and write a gallery", 90, setupDemo});

}  // namespace
}  // namespace vfd::cli
