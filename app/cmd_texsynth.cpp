// vfd texsynth --design PLANE.json --exemplar T.png -o OUT.png [--size WxH]
// vfd texsynth [MESH] --design D.json --exemplar T.png -o OUT.ply [--render OUT.png]:
// texture synthesis whose pattern turns with the designed field (paper §7.3;
// texsynth/planar_synthesis.hpp, texsynth/surface_synthesis.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "colour_bytes.hpp"
#include "design_run.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/vertex_color_picture.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"
#include "vfd/texsynth/texture_scale.hpp"

namespace vfd::cli {

namespace {

using namespace vfd::texsynth;

struct TexsynthArgs {
  fs::path mesh, design, exemplar, output, uv, report, render;
  std::vector<fs::path> maps;
  std::string size, view;
  int levels = 0;
  int points = 100000;
  int neighborhood = 7;
  int passes = 2;
  int coherence_set = 2;
  bool exact = false;
  bool scale = false;
};

/// "WxH" -> (W, H); throws InvalidInputError naming --size.
std::pair<int, int> parseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w < 1 || h < 1 ||
      w > 16384 || h > 16384)
    throw InvalidInputError("--size: expected WxH with 1 <= W, H <= 16384 (got '" + text + "')");
  return {w, h};
}

/// OUT.png + normal.png -> OUT_normal.png (the map's extension kept).
fs::path mapOutput(const fs::path& output, const fs::path& map) {
  return output.parent_path() /
         (output.stem().string() + "_" + map.stem().string() + map.extension().string());
}

Image readInput(const fs::path& file, const char* what) {
  requireInputFile(file);
  Image img = withFile(file, {}, [&] { return readImage(file); });
  if (img.channels < 1 || img.channels > 4 || img.width < 1 || img.height < 1)
    throw InvalidInputError(file.string() + ": " + what + " has no usable channels");
  return img;
}

/// The --maps images; each must have the exemplar's size.
std::vector<Image> readMaps(const std::vector<fs::path>& files, const Image& exemplar) {
  std::vector<Image> maps;
  for (const fs::path& m : files) {
    maps.push_back(readInput(m, "map"));
    if (maps.back().width != exemplar.width || maps.back().height != exemplar.height)
      throw InvalidInputError(m.string() + ": map is " + std::to_string(maps.back().width) + "x" +
                              std::to_string(maps.back().height) + ", the exemplar " +
                              std::to_string(exemplar.width) + "x" +
                              std::to_string(exemplar.height));
  }
  return maps;
}

std::string lowerExtension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return e;
}

/// The search options both modes share, from the flags, checked before any
/// work (texsynth/synthesis_options.hpp); min_passes: the mode's least.
SynthesisOptions synthesisOptions(const TexsynthArgs& a, const CommonOptions& common,
                                  int min_passes, const Image& exemplar) {
  SynthesisOptions o;
  o.neighborhood = a.neighborhood;
  o.passes = a.passes;
  o.exact = a.exact;
  o.coherence_set = a.coherence_set;
  o.seed = common.seed;
  o.threads = common.threads;
  checkSynthesisOptions(o, min_passes, exemplar.channels);
  return o;
}

/// Refuses an exemplar under min_side or over 8192 pixels on a side; `why`
/// says what needs min_side.
void checkExemplarSize(const fs::path& file, const Image& exemplar, int min_side,
                       const std::string& why) {
  const std::string size = std::to_string(exemplar.width) + "x" + std::to_string(exemplar.height);
  if (std::min(exemplar.width, exemplar.height) < min_side)
    throw InvalidInputError(file.string() + ": exemplar is " + size + ", too small for " + why +
                            " (needs " + std::to_string(min_side) + " a side)");
  if (exemplar.width > 8192 || exemplar.height > 8192)
    throw InvalidInputError(file.string() + ": exemplar is " + size +
                            ", larger than 8192 on a side");
}

/// The report's keys both modes write.
nlohmann::json reportOf(const TexsynthArgs& a, const SynthesisOptions& o, int levels,
                        double mean_error, double ms) {
  return {{"design", a.design.string()},
          {"exemplar", a.exemplar.string()},
          {"levels", levels},
          {"neighborhood", o.neighborhood},
          {"passes", o.passes},
          {"search", o.exact ? "exact" : "k-coherence"},
          {"seed", o.seed},
          {"mean_neighborhood_error", mean_error},
          {"milliseconds", ms}};
}

/// The report's texture_scale: [least, largest] of the scale used, null when off.
template <class T>
nlohmann::json scaleRange(const std::vector<T>& scale) {
  if (scale.empty()) return nullptr;
  const auto [lo, hi] = std::minmax_element(scale.begin(), scale.end());
  return {*lo, *hi};
}

/// Surface mode: vfd texsynth MESH --design D.json --exemplar T.png -o OUT.ply.
void runSurfaceTexsynth(const TexsynthArgs& a, const CommonOptions& common, Design design) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (!a.mesh.empty()) {
    requireInputFile(a.mesh);
    design.domain.path = fs::absolute(a.mesh).string();
  }
  if (lowerExtension(a.output) != ".ply")
    throw InvalidInputError(a.output.string() +
                            ": on a mesh -o writes per-vertex colours as a .ply file");
  if (!a.render.empty() && lowerExtension(a.render) != ".png")
    throw InvalidInputError(a.render.string() + ": --render writes a .png file");
  if (!a.uv.empty())
    throw InvalidInputError(a.uv.string() +
                            ": on a mesh the exemplar coordinates are the PLY's u v properties "
                            "(no --uv file)");
  if (!a.size.empty() && a.render.empty())
    throw InvalidInputError("--size: on a mesh it sets the --render picture's size");
  const Image exemplar = readInput(a.exemplar, "exemplar");
  const std::vector<Image> maps = readMaps(a.maps, exemplar);
  std::vector<fs::path> inputs = {a.design, a.exemplar, design.resolvedPath()};
  inputs.insert(inputs.end(), a.maps.begin(), a.maps.end());
  std::vector<fs::path> outputs = {a.output, a.render, a.report};
  std::vector<fs::path> map_outputs;
  for (const fs::path& m : a.maps) {
    map_outputs.push_back(a.output.parent_path() /
                          (a.output.stem().string() + "_" + m.stem().string() + ".ply"));
    outputs.push_back(map_outputs.back());
  }
  checkOutputs(outputs, inputs);

  SurfaceSynthesisOptions o;
  static_cast<SynthesisOptions&>(o) = synthesisOptions(a, common, 0, exemplar);
  o.levels = a.levels > 0 ? a.levels : 3;
  o.points = a.points;
  if (o.levels > 6) throw InvalidInputError("--levels must be 1 to 6 on a mesh");
  if (o.points < 1 || o.points > 4000000) throw InvalidInputError("--points must be 1 to 4000000");
  checkExemplarSize(a.exemplar, exemplar, (2 * o.neighborhood + 2) << (o.levels - 1),
                    std::to_string(o.levels) + " levels with a " + std::to_string(o.neighborhood) +
                        "x" + std::to_string(o.neighborhood) + " neighbourhood");
  VertexColorPictureOptions po;
  if (!a.size.empty()) std::tie(po.width, po.height) = parseSize(a.size);
  if (!a.view.empty()) po.camera = parseView(a.view);

  ProgressBar bar(common.quiet);
  const ProgressFn progress = bar.callback();
  DesignRunOptions ro;
  ro.threads = common.threads;
  ro.analyze = false;
  ro.progress = [&progress](double f, const std::string& what) {
    if (progress) progress(0.1 * f, what);
  };
  const DesignRun run = runDesign(design, a.design, ro);
  if (a.scale) {
    TextureScaleOptions to;
    to.threads = common.threads;
    o.scale = meshElementScale(design, run.designed, to);
  }
  o.progress = [&progress](double f, const std::string& what) {
    if (progress) progress(0.1 + 0.85 * f, what);
  };
  const SurfaceSynthesis result =
      withFile(a.exemplar, {}, [&] { return synthesizeSurface(exemplar, run.designed.field, o); });
  const Mesh& mesh = *result.mesh;
  const int c = result.channels;
  SavePlyOptions ply;
  ply.colors = vertexColourBytes(result.colors, c, exemplar.encoding);
  ply.uv.resize(result.coords.size());
  for (size_t v = 0; v < result.coords.size(); ++v)
    ply.uv[v] = Vec2((result.coords[v].x + 0.5) / exemplar.width,
                     (result.coords[v].y + 0.5) / exemplar.height);
  savePly(a.output, mesh, ply);
  for (size_t m = 0; m < maps.size(); ++m) {
    const Image carried =
        transferMap(maps[m], result.coords, mesh.numVertices(), 1, exemplar.width, exemplar.height);
    SavePlyOptions mp;
    mp.colors = vertexColourBytes(carried.pixels, carried.channels, carried.encoding);
    mp.uv = ply.uv;
    savePly(map_outputs[m], mesh, mp);
  }
  if (!a.render.empty()) {
    po.threads = common.threads;
    writeImage(a.render, vertexColorPicture(mesh, vertexColoursOf(ply.colors), po));
  }
  bar.finish();
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  if (!a.report.empty()) {
    nlohmann::json r = reportOf(a, o, result.levels, result.mean_error, ms);
    r["mesh"] = design.resolvedPath().string();
    r["level_vertices"] = result.level_vertices;
    r["texture_scale"] = scaleRange(o.scale);
    writeTextAtomically(a.report, r.dump(2) + "\n");
  }
  if (!common.quiet) {
    std::cout << a.exemplar.filename().string() << " -> " << mesh.numVertices() << " vertices of "
              << design.resolvedPath().filename().string() << ", " << result.levels << " levels, "
              << (o.exact ? "exact" : "k-coherence") << " search: mean neighbourhood error "
              << result.mean_error << " (" << static_cast<long long>(ms) << " ms)\n";
    for (const auto& w : run.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
}

void runTexsynth(const TexsynthArgs& a, const CommonOptions& common) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const Design design = loadDesignInput(a.design);
  if (design.domain.kind == Domain::Kind::Mesh) {
    runSurfaceTexsynth(a, common, design);
    return;
  }
  if (!a.mesh.empty())
    throw InvalidInputError(a.mesh.string() + ": a MESH needs a design with a mesh domain");
  if (!a.render.empty() || !a.view.empty())
    throw InvalidInputError(
        "--render and --view draw a mesh: the design's domain is a " +
        std::string(design.domain.kind == Domain::Kind::Image ? "photo" : "plane"));
  // Inputs, then the outputs' names, before any work.
  const Image exemplar = readInput(a.exemplar, "exemplar");
  const ImageFileSpec spec = withFile(a.exemplar, {}, [&] { return readImageSpec(a.exemplar); });
  const std::vector<Image> maps = readMaps(a.maps, exemplar);
  std::vector<fs::path> inputs = {a.design, a.exemplar};
  if (design.domain.kind == Domain::Kind::Image) inputs.push_back(design.resolvedPath());
  inputs.insert(inputs.end(), a.maps.begin(), a.maps.end());
  std::vector<fs::path> outputs = {a.output, a.uv, a.report};
  for (const fs::path& m : a.maps) outputs.push_back(mapOutput(a.output, m));
  checkOutputs(outputs, inputs);
  if (!a.uv.empty()) {
    const std::string e = lowerExtension(a.uv);
    if (e != ".exr" && e != ".tif" && e != ".tiff")
      throw InvalidInputError(a.uv.string() + ": --uv is written as float: use .exr or .tif");
  }

  int W = 0, H = 0;
  if (!a.size.empty()) {
    std::tie(W, H) = parseSize(a.size);
  } else if (design.domain.kind == Domain::Kind::Image) {
    const fs::path photo = design.resolvedPath();
    const ImageFileSpec ps = withFile(photo, {}, [&] { return readImageSpec(photo); });
    W = ps.width;
    H = ps.height;
  } else {
    W = static_cast<int>(std::lround(design.domain.size.x()));
    H = static_cast<int>(std::lround(design.domain.size.y()));
  }

  PlanarSynthesisOptions o;
  static_cast<SynthesisOptions&>(o) = synthesisOptions(a, common, 1, exemplar);
  o.levels = a.levels;
  checkExemplarSize(a.exemplar, exemplar, 2 * o.neighborhood,
                    "a " + std::to_string(o.neighborhood) + "x" + std::to_string(o.neighborhood) +
                        " neighbourhood");

  DesignRunOptions ro;
  ro.threads = common.threads;
  ro.analyze = false;
  const DesignRun run = runDesign(design, a.design, ro);
  SampleGridOptions so;
  so.threads = common.threads;
  const FieldGrid field = sampleFieldGrid(run.designed.field, W, H, so);
  if (a.scale) {
    TextureScaleOptions to;
    to.threads = common.threads;
    o.scale = planarElementScale(run.designed, W, H, to);
  }

  ProgressBar bar(common.quiet);
  o.progress = bar.callback();
  const PlanarSynthesis result =
      withFile(a.exemplar, {}, [&] { return synthesizePlanar(exemplar, field, o); });
  bar.finish();

  WriteOptions wo;
  const std::string ext = lowerExtension(a.output);
  if (spec.depth == BitDepth::U16 && (ext == ".png" || ext == ".tif" || ext == ".tiff"))
    wo.depth = BitDepth::U16;
  writeImage(a.output, result.image, wo);
  for (size_t m = 0; m < maps.size(); ++m) {
    const Image carried =
        transferMap(maps[m], result.coords, W, H, exemplar.width, exemplar.height);
    writeImage(mapOutput(a.output, a.maps[m]), carried);
  }
  if (!a.uv.empty()) {
    // u, v: the exemplar pixel centre the colour came from, in [0, 1] (x right,
    // y down); third channel the same as integer pixel indices are exact.
    Image uv(W, H, 3, Encoding::Linear);
    for (size_t i = 0; i < result.coords.size(); ++i) {
      uv.pixels[i * 3 + 0] = (result.coords[i].x + 0.5f) / exemplar.width;
      uv.pixels[i * 3 + 1] = (result.coords[i].y + 0.5f) / exemplar.height;
      uv.pixels[i * 3 + 2] = 0;
    }
    WriteOptions uo;
    uo.depth = BitDepth::Float;
    writeImage(a.uv, uv, uo);
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  if (!a.report.empty()) {
    nlohmann::json r = reportOf(a, o, result.levels, result.mean_error, ms);
    r["size"] = {W, H};
    r["texture_scale"] = scaleRange(o.scale);
    writeTextAtomically(a.report, r.dump(2) + "\n");
  }
  if (!common.quiet)
    std::cout << a.exemplar.filename().string() << " -> " << W << "x" << H << ", " << result.levels
              << " levels, " << (o.exact ? "exact" : "k-coherence")
              << " search: mean neighbourhood error " << result.mean_error << " ("
              << static_cast<long long>(ms) << " ms)\n";
}

Action setupTexsynth(CLI::App& sub, const CommonOptions& common) {
  auto a = std::make_shared<TexsynthArgs>();
  sub.add_option("MESH", a->mesh, "Mesh to texture (replaces the design's domain mesh)");
  sub.add_option("--design", a->design,
                 "Design document whose field orients the texture (plane or image domain: an "
                 "image; mesh domain: per-vertex colours)")
      ->required();
  sub.add_option("--exemplar", a->exemplar,
                 "Exemplar texture (PNG, JPEG, TIFF, EXR; grey, RGB or RGBA; 8/16-bit); its x "
                 "axis follows the field")
      ->required();
  sub.add_option("-o,--output", a->output,
                 "Image to write (.png, .tif, .exr, .jpg), or on a mesh the finest mesh with "
                 "per-vertex colours (.ply: red green blue uchar, exemplar coordinates u v)")
      ->required();
  sub.add_option("--size", a->size,
                 "Output size WxH (default: the domain's size); on a mesh the --render "
                 "picture's (default 800x800)");
  sub.add_option("--levels", a->levels,
                 "Pyramid levels (0 = automatic; on a mesh 3: point levels 4x apart)")
      ->capture_default_str();
  sub.add_option("--points", a->points,
                 "Mesh: points wanted on the finest level (the domain mesh is subdivided 1 -> 4 "
                 "until it has them)")
      ->capture_default_str();
  sub.add_option("--render", a->render, "Mesh: also draw the textured mesh (.png)");
  sub.add_option("--view", a->view, kViewHelp);
  sub.add_option("--neighborhood", a->neighborhood, "Neighbourhood side K (odd, 3 to 15)")
      ->capture_default_str();
  sub.add_option("--passes", a->passes, "Correction passes per level")->capture_default_str();
  sub.add_option("--coherence-set", a->coherence_set,
                 "k-coherence set size (Tong et al. 2002) of the fast search, with a kd-tree "
                 "fallback over PCA-reduced neighbourhoods; 0: plain coherence (faster)")
      ->capture_default_str();
  sub.add_flag("--scale", a->scale,
               "Let the elements set the texture scale: each element's magnitude (a regular "
               "element's vector length, a singular one's strength) blended with the field's decay "
               "weights, relative to their geometric mean, clamped to 0.5-2 (off: the exemplar's "
               "scale everywhere)");
  sub.add_flag("--exact", a->exact,
               "Exhaustive neighbourhood search (the reference; slow) instead of k-coherence "
               "candidates");
  sub.add_option("--uv", a->uv,
                 "Write for each output pixel the exemplar coordinate its colour came from "
                 "(.exr/.tif float: u, v in [0, 1] at exemplar pixel centres, y down)");
  sub.add_option("--maps", a->maps,
                 "Other maps of the same exemplar (same size) to carry through the same "
                 "mapping, comma-separated; written as OUT_<map name>.<map extension>")
      ->delimiter(',');
  sub.add_option("--report", a->report, "Write the run's figures (JSON)");
  sub.footer(
      "Synthesises coarse to fine over Gaussian pyramids; each pixel's (or mesh point's)\n"
      "neighbourhood is read in the frame of the field there, so the pattern turns with the\n"
      "field. On a mesh the points are the vertices of the domain mesh subdivided 1 -> 4\n"
      "(one finest edge = one exemplar pixel), visited in a sweep along the field, then\n"
      "refined. The same --seed gives the same bytes for any --threads.");
  return [a, &common] { runTexsynth(*a, common); };
}

[[maybe_unused]] const bool texsynth_registered = registerCommand(
    {"texsynth", "Synthesise a texture oriented by the designed field (Wei-Levoy, Turk 2001)", 30,
     setupTexsynth});

}  // namespace
}  // namespace vfd::cli
