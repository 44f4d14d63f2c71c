// vfd texsynth --design PLANE.json --exemplar T.png -o OUT.png [--size WxH]:
// texture synthesis whose pattern turns with the designed field (paper §7.3,
// planar mode; texsynth/planar_synthesis.hpp).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "design_run.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"

namespace vfd::cli {

namespace {

using namespace vfd::texsynth;

struct TexsynthArgs {
  fs::path design, exemplar, output, uv, report;
  std::vector<fs::path> maps;
  std::string size;
  int levels = 0;
  int neighborhood = 7;
  int passes = 2;
  bool exact = false;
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

void runTexsynth(const TexsynthArgs& a, const CommonOptions& common) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const Design design = loadDesignInput(a.design);
  if (design.domain.kind == Domain::Kind::Mesh)
    throw InvalidInputError(a.design.string() +
                            ": a mesh domain needs the surface mode, which is not built yet "
                            "(only plane and image domains are synthesised)");
  // Inputs, then the outputs' names, before any work.
  const Image exemplar = readInput(a.exemplar, "exemplar");
  const ImageFileSpec spec = withFile(a.exemplar, {}, [&] { return readImageSpec(a.exemplar); });
  std::vector<Image> maps;
  for (const fs::path& m : a.maps) {
    maps.push_back(readInput(m, "map"));
    if (maps.back().width != exemplar.width || maps.back().height != exemplar.height)
      throw InvalidInputError(m.string() + ": map is " + std::to_string(maps.back().width) + "x" +
                              std::to_string(maps.back().height) + ", the exemplar " +
                              std::to_string(exemplar.width) + "x" +
                              std::to_string(exemplar.height));
  }
  std::vector<fs::path> inputs = {a.design, a.exemplar};
  if (design.domain.kind == Domain::Kind::Image) inputs.push_back(design.resolvedPath());
  inputs.insert(inputs.end(), a.maps.begin(), a.maps.end());
  std::vector<fs::path> outputs = {a.output, a.uv, a.report};
  for (const fs::path& m : a.maps) outputs.push_back(mapOutput(a.output, m));
  checkOutputs(outputs, inputs);
  if (!a.uv.empty()) {
    std::string e = a.uv.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char ch) { return std::tolower(ch); });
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
  o.levels = a.levels;
  o.neighborhood = a.neighborhood;
  o.passes = a.passes;
  o.exact = a.exact;
  o.seed = common.seed;
  o.threads = common.threads;
  // Option checks (before the design's field is built).
  if (o.neighborhood < 3 || o.neighborhood > 15 || o.neighborhood % 2 == 0)
    throw InvalidInputError("--neighborhood must be odd, 3 to 15");
  if (exemplar.width < 2 * o.neighborhood || exemplar.height < 2 * o.neighborhood)
    throw InvalidInputError(a.exemplar.string() + ": exemplar is " +
                            std::to_string(exemplar.width) + "x" + std::to_string(exemplar.height) +
                            ", too small for a " + std::to_string(o.neighborhood) + "x" +
                            std::to_string(o.neighborhood) + " neighbourhood");
  if (exemplar.width > 8192 || exemplar.height > 8192)
    throw InvalidInputError(a.exemplar.string() + ": exemplar is " +
                            std::to_string(exemplar.width) + "x" + std::to_string(exemplar.height) +
                            ", larger than 8192 on a side");

  DesignRunOptions ro;
  ro.threads = common.threads;
  ro.analyze = false;
  const DesignRun run = runDesign(design, a.design, ro);
  SampleGridOptions so;
  so.threads = common.threads;
  const FieldGrid field = sampleFieldGrid(run.designed.field, W, H, so);

  ProgressBar bar(common.quiet);
  o.progress = bar.callback();
  const PlanarSynthesis result =
      withFile(a.exemplar, {}, [&] { return synthesizePlanar(exemplar, field, o); });
  bar.finish();

  WriteOptions wo;
  const std::string ext = [&] {
    std::string e = a.output.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char ch) { return std::tolower(ch); });
    return e;
  }();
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
    nlohmann::json r = {{"design", a.design.string()},
                        {"exemplar", a.exemplar.string()},
                        {"size", {W, H}},
                        {"levels", result.levels},
                        {"neighborhood", o.neighborhood},
                        {"passes", o.passes},
                        {"search", o.exact ? "exact" : "coherent"},
                        {"seed", o.seed},
                        {"mean_neighborhood_error", result.mean_error},
                        {"milliseconds", ms}};
    writeTextAtomically(a.report, r.dump(2) + "\n");
  }
  if (!common.quiet)
    std::cout << a.exemplar.filename().string() << " -> " << W << "x" << H << ", " << result.levels
              << " levels, " << (o.exact ? "exact" : "coherent")
              << " search: mean neighbourhood error " << result.mean_error << " ("
              << static_cast<long long>(ms) << " ms)\n";
}

Action setupTexsynth(CLI::App& sub, const CommonOptions& common) {
  auto a = std::make_shared<TexsynthArgs>();
  sub.add_option("--design", a->design,
                 "Design document (plane or image domain) whose field orients the texture")
      ->required();
  sub.add_option("--exemplar", a->exemplar,
                 "Exemplar texture (PNG, JPEG, TIFF, EXR; grey, RGB or RGBA; 8/16-bit); its x "
                 "axis follows the field")
      ->required();
  sub.add_option("-o,--output", a->output, "Image to write (.png, .tif, .exr, .jpg)")->required();
  sub.add_option("--size", a->size, "Output size WxH (default: the domain's size)");
  sub.add_option("--levels", a->levels, "Pyramid levels (0 = automatic)")->capture_default_str();
  sub.add_option("--neighborhood", a->neighborhood, "Neighbourhood side K (odd, 3 to 15)")
      ->capture_default_str();
  sub.add_option("--passes", a->passes, "Correction passes per level")->capture_default_str();
  sub.add_flag("--exact", a->exact,
               "Exhaustive neighbourhood search (the reference; slow) instead of coherent "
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
      "Synthesises coarse to fine over Gaussian pyramids; each pixel's neighbourhood is read in\n"
      "the frame of the field at that pixel, so the pattern turns with the field. The same\n"
      "--seed gives the same bytes for any --threads.");
  return [a, &common] { runTexsynth(*a, common); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"texsynth", "Synthesise a texture oriented by the designed field (Wei-Levoy, Turk 2001)", 30,
     setupTexsynth});

}  // namespace
}  // namespace vfd::cli
