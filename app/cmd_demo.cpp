// vfd demo [-o DIR]: the main job on the bundled samples, with a gallery.
// Steps register themselves (demo.hpp); the design steps are here.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "demo.hpp"
#include "design_run.hpp"
#include "vfd/core/atomic_file.hpp"
#include "vfd/core/design_io.hpp"

namespace vfd::cli {
namespace {

std::vector<DemoStep>& demoSteps() {
  static std::vector<DemoStep> steps;
  return steps;
}

/// A planar design with one element of most kinds, so that the field has a
/// source, a sink, a saddle and a center to find.
Design demoPlaneDesign() {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = {640, 480};
  d.domain.resolution = 128;
  d.decay = 1.0 / (150.0 * 150.0);
  auto add = [&](ElementType type, double x, double y, double strength, double rotation = 0.0) {
    Element e;
    e.type = type;
    e.at = {x, y, 0};
    e.strength = strength;
    e.rotation = rotation;
    d.elements.push_back(e);
  };
  add(ElementType::Source, 130, 150, 1.0);
  add(ElementType::Saddle, 320, 230, 1.0, 0.4);
  add(ElementType::Sink, 520, 330, 1.0);
  add(ElementType::CcwCenter, 500, 110, 0.8);
  Element regular;
  regular.type = ElementType::Regular;
  regular.at = {140, 400, 0};
  regular.vector = {1.0, -0.3, 0};
  regular.decay = 1.0 / (100.0 * 100.0);
  d.elements.push_back(regular);
  return d;
}

/// Designs a field on the plane: the document, its report, the field as EXR
/// and two pictures (grey and coloured by curl).
std::vector<GalleryItem> planeDesignStep(const DemoContext& ctx) {
  const fs::path doc = ctx.out_dir / "plane_design.json";
  saveDesign(demoPlaneDesign(), doc);
  const Design design = loadDesignInput(doc);
  DesignOutputs outputs;
  outputs.report = ctx.out_dir / "plane_report.json";
  outputs.field = ctx.out_dir / "plane_field.exr";
  outputs.picture = ctx.out_dir / "plane_field.png";
  outputs.picture_options.seed = static_cast<std::uint32_t>(ctx.common->seed);
  checkOutputKinds(design, outputs);
  checkOutputs({outputs.report, outputs.field, outputs.picture}, {doc});
  const DesignRun run = runDesign(design, doc, {ctx.common->threads, ctx.progress});
  writeDesignOutputs(run, outputs);
  DesignOutputs curl;
  curl.picture = ctx.out_dir / "plane_field_curl.png";
  curl.picture_options = outputs.picture_options;
  curl.picture_options.coloring = PictureOptions::Coloring::Curl;
  writeDesignOutputs(run, curl);
  return {{"Field design on the plane",
           "A source, a saddle, a sink, a counter-clockwise center and a regular element on a "
           "640 x 480 plane (vfd design plane_design.json --picture ...): " + summaryLine(run) +
               ". Dots mark the singularities the analysis found (source green, sink red, saddle "
               "yellow with its eigen-directions, foci with a white core); incoming separatrices "
               "are green, outgoing red. Elements interact: next to the sink the center becomes "
               "a focus. The second picture is coloured by curl (blue clockwise, red "
               "counter-clockwise).",
           {"plane_field.png", "plane_field_curl.png", doc.filename().string(),
            outputs.report.filename().string(), outputs.field.filename().string()}}};
}

/// Checks the bundled meshes as domains: vertices, faces, Euler
/// characteristic and boundary loops of each after one level of subdivision.
std::vector<GalleryItem> meshDomainStep(const DemoContext& ctx) {
  const fs::path meshes = ctx.samples_root / "meshes";
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(meshes, ec)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".obj" || ext == ".ply" || ext == ".off") files.push_back(e.path());
  }
  if (files.empty()) return {};
  std::sort(files.begin(), files.end());
  GalleryItem item{"Mesh domains", "The bundled meshes as design domains (vfd design on "
                                   "{\"domain\": {\"kind\": \"mesh\", ...}, \"elements\": []}):",
                   {}};
  for (size_t i = 0; i < files.size(); ++i) {
    Design d;
    d.domain.kind = Domain::Kind::Mesh;
    d.domain.path = fs::absolute(files[i]).string();
    const std::string stem = files[i].stem().string();
    const fs::path report = ctx.out_dir / ("mesh_" + stem + "_report.json");
    DesignOutputs outputs;
    outputs.report = report;
    checkOutputs({report}, {files[i]});
    const DesignRun run = runDesign(d, files[i], {ctx.common->threads, {}});
    writeDesignOutputs(run, outputs);
    const DomainSummary& m = run.report.domain;
    item.description += " " + files[i].filename().string() + ": " + std::to_string(m.vertices) +
                        " vertices, " + std::to_string(m.faces) + " faces, Euler characteristic " +
                        std::to_string(m.euler_characteristic) + ", " +
                        std::to_string(m.boundary_loops) + " boundary loops" +
                        (i + 1 < files.size() ? ";" : ".");
    item.files.push_back(report.filename().string());
    vfd::report(ctx.progress, double(i + 1) / files.size(), "meshes");
  }
  return {item};
}

[[maybe_unused]] const bool plane_registered = registerDemoStep({"plane design", 10, planeDesignStep});
[[maybe_unused]] const bool mesh_registered = registerDemoStep({"mesh domains", 50, meshDomainStep});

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

namespace {

[[maybe_unused]] const bool registered =
    registerCommand({"demo", "Run the main job on the bundled samples and write a gallery", 90,
                     setupDemo});

}  // namespace
}  // namespace vfd::cli
