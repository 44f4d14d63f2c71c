// vfd demo [-o DIR]: the main job on the bundled samples, with a gallery.
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "design_run.hpp"
#include "vfd/core/atomic_file.hpp"
#include "vfd/core/design_io.hpp"

namespace vfd::cli {
namespace {

/// A planar design with one element of most kinds, so that the field has a
/// source, a sink, a saddle and a center to find.
Design demoPlaneDesign() {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = {512, 512};
  d.domain.resolution = 128;
  d.decay = 1.0 / (160.0 * 160.0);
  auto add = [&](ElementType type, double x, double y, double strength) {
    Element e;
    e.type = type;
    e.at = {x, y, 0};
    e.strength = strength;
    d.elements.push_back(e);
  };
  add(ElementType::Source, 120, 140, 1.0);
  add(ElementType::Sink, 390, 380, 1.0);
  add(ElementType::Saddle, 256, 260, 1.0);
  add(ElementType::CcwCenter, 400, 120, 0.8);
  Element regular;
  regular.type = ElementType::Regular;
  regular.at = {110, 420, 0};
  regular.vector = {1.0, -0.3, 0};
  d.elements.push_back(regular);
  return d;
}

struct GalleryItem {
  std::string title;
  std::string description;
  std::vector<std::string> files;  // relative to the gallery folder
};

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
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
  sub.add_option("-o,--output", *dir, "Folder for the results and the gallery (index.html)")
      ->capture_default_str();
  sub.footer("Runs the main job of every app on the bundled samples and writes a gallery.");
  return [dir, &common] {
    std::error_code ec;
    fs::create_directories(*dir, ec);
    if (ec || !fs::is_directory(*dir))
      throw IoError(dir->string() + ": cannot create the folder (" + ec.message() + ")");
    std::vector<GalleryItem> gallery;
    ProgressBar bar(common.quiet);

    // 1. A field designed on the plane: document, report (and picture).
    {
      const fs::path doc = *dir / "plane_design.json";
      const fs::path report = *dir / "plane_report.json";
      saveDesign(demoPlaneDesign(), doc);
      const Design design = loadDesignInput(doc);
      DesignOutputs outputs;
      outputs.report = report;
      checkOutputs({outputs.report, outputs.picture}, {doc});
      const DesignRun run = runDesign(design, doc, {common.threads, bar.callback()});
      writeDesignOutputs(run, outputs);
      gallery.push_back({"Field design on the plane",
                         "A source, a sink, a saddle, a counter-clockwise center and a regular "
                         "element on a 512 x 512 plane. " + summaryLine(run) + ".",
                         {doc.filename().string(), report.filename().string()}});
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

[[maybe_unused]] const bool registered =
    registerCommand({"demo", "Run the main job on the bundled samples and write a gallery", 90,
                     setupDemo});

}  // namespace
}  // namespace vfd::cli
