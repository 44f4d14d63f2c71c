// vfd paint PHOTO --design D.json [--style S] -o OUT.png: Hertzmann's layered
// painting with strokes along the designed field (paper §7.1).
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "paint_run.hpp"

namespace vfd::cli {

namespace {

using namespace vfd::painterly;

/// Command-line overrides of the style; an option counts when it was given.
struct StyleFlags {
  double threshold = 0, curvature = 0, blur = 0, opacity = 0, grid = 0;
  int min_length = 0, max_length = 0;
  std::vector<double> brushes;
  double jitter[6] = {0, 0, 0, 0, 0, 0};
  std::vector<std::pair<CLI::Option*, std::function<void(PaintStyle&)>>> given;
};

struct PaintArgs {
  fs::path photo, design, output, strokes, report, preset_file;
  std::string style = "impressionist";
  std::string direction = "field";
  std::string reference = "author";
  std::string rules;  // author rules, overriding --reference
  double texture = 0;
  std::vector<double> light;  // azimuth, elevation (degrees)
  StyleFlags flags;
};

Action setupPaint(CLI::App& sub, const CommonOptions& common) {
  auto a = std::make_shared<PaintArgs>();
  sub.add_option("PHOTO", a->photo,
                 "Photo to paint (PNG, JPEG, TIFF, EXR; grey, RGB or RGBA; 8/16-bit)")
      ->required();
  sub.add_option("--design", a->design,
                 "Design document whose field steers the strokes (an image domain must be the "
                 "photo's size; a plane domain is scaled to the photo). Required unless "
                 "--direction gradient");
  sub.add_option("-o,--output", a->output, "Painting to write (.png, .tif, .jpg, .exr)")
      ->required();
  sub.add_option("--style", a->style,
                 "Hertzmann's preset: impressionist, expressionist, colorist, pointillist")
      ->capture_default_str();
  sub.add_option("--preset-file", a->preset_file,
                 "JSON style overriding the preset (keys: style, threshold, brushes, curvature, "
                 "blur, opacity, grid, min_length, max_length, jitter{hue,saturation,value,red,"
                 "green,blue})");
  sub.add_option("--direction", a->direction,
                 "Stroke directions: field (the design), gradient (Hertzmann: across the "
                 "photo's luminance gradient) or blend (w*field + (1-w)*gradient, "
                 "w = max over elements of exp(-decay*|p-p0|^2))")
      ->capture_default_str();
  sub.add_option("--reference", a->reference,
                 "Whose definitions: author (Hertzmann's Java implementation, the look of his "
                 "published pictures) or paper (the formulas of his 1998 paper)")
      ->capture_default_str();
  sub.add_option(
      "--rules", a->rules,
      "The author's rules to use, comma-separated, the others the paper's (overrides "
      "--reference): blur, window, start, gradient, tracing, filter, brush, order, color, "
      "canvas; 'none' for none");
  sub.add_option("--texture", a->texture,
                 "Paint texture (Hertzmann 2002): strokes deposit height from a bristle brush "
                 "texture and the painting is lit as that relief; the relief's strength "
                 "(0 = flat, 1 = moderate)")
      ->capture_default_str();
  sub.add_option("--light", a->light,
                 "Light of the texture: azimuth and elevation in degrees (azimuth "
                 "counter-clockwise from the right as seen on screen), e.g. 135,45 (upper left)")
      ->delimiter(',')
      ->expected(2);
  sub.add_option("--strokes", a->strokes,
                 "Write every stroke (JSON: layer, radius, color, points)");
  sub.add_option("--report", a->report, "Write the run's figures per layer (JSON)");

  StyleFlags& f = a->flags;
  const auto flag = [&](const char* name, auto& target, const char* help, auto apply) {
    CLI::Option* o = sub.add_option(name, target, help);
    f.given.emplace_back(o, apply);
    return o;
  };
  flag("--threshold", f.threshold,
       "T: mean colour error (0-255 RGB distance) of a cell that gets a stroke",
       [&f](PaintStyle& s) { s.threshold = f.threshold; });
  flag("--brushes", f.brushes, "Brush radii in pixels, coarse to fine, e.g. 8,4,2",
       [&f](PaintStyle& s) { s.brushes = f.brushes; })
      ->delimiter(',');
  flag("--curvature", f.curvature, "fc in [0, 1]: curvature filter (1 = none)",
       [&f](PaintStyle& s) { s.curvature = f.curvature; });
  flag("--blur", f.blur, "f_sigma: reference blur sigma = f_sigma * R",
       [&f](PaintStyle& s) { s.blur = f.blur; });
  flag("--opacity", f.opacity, "alpha in (0, 1]: stroke opacity",
       [&f](PaintStyle& s) { s.opacity = f.opacity; });
  flag("--grid", f.grid, "f_g: grid cell = f_g * R pixels",
       [&f](PaintStyle& s) { s.grid = f.grid; });
  flag("--min-length", f.min_length, "minL: control points before the colour test may end a stroke",
       [&f](PaintStyle& s) { s.min_length = f.min_length; });
  flag("--max-length", f.max_length, "maxL: control points a stroke may add",
       [&f](PaintStyle& s) { s.max_length = f.max_length; });
  const char* jitterNames[6] = {"--jitter-hue", "--jitter-saturation", "--jitter-value",
                                "--jitter-red", "--jitter-green",      "--jitter-blue"};
  for (int k = 0; k < 6; ++k)
    flag(jitterNames[k], f.jitter[k], "Colour jitter factor (0 = none)", [&f, k](PaintStyle& s) {
      double* fields[6] = {&s.jitter.hue, &s.jitter.saturation, &s.jitter.value,
                           &s.jitter.red, &s.jitter.green,      &s.jitter.blue};
      *fields[k] = f.jitter[k];
    });
  sub.footer(
      "Paints the photo in layers of curved brush strokes, coarse to fine (Hertzmann 1998), the\n"
      "strokes following the designed field. Per-layer figures go to stderr (unless --quiet).\n"
      "Order of precedence: --style, then --preset-file, then the flags above.");

  return [a, &common] {
    PaintRequest req;
    req.photo = a->photo;
    req.design = a->design;
    req.output = a->output;
    req.strokes = a->strokes;
    req.report = a->report;
    if (!a->preset_file.empty()) req.other_inputs.push_back(a->preset_file);
    req.direction = directionFromString(a->direction);
    // The style: preset, preset file, then flags.
    PaintStyle style = preset(a->style);
    if (!a->preset_file.empty()) {
      requireInputFile(a->preset_file);
      std::ifstream in(a->preset_file);
      std::stringstream text;
      text << in.rdbuf();
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(text.str());
      } catch (const nlohmann::json::parse_error& e) {
        throw InvalidInputError(a->preset_file.string() + ": not valid JSON (" + e.what() + ")");
      }
      style = applyStyleJson(style, j, a->preset_file.string());
    }
    for (const auto& [opt, apply] : a->flags.given)
      if (opt->count() > 0) apply(style);
    validate(style, "command line");
    req.style = style;
    req.style_name = a->style;
    req.rules = rulesOf(referenceFromString(a->reference));
    req.texture.strength = a->texture;
    if (a->light.size() == 2) {
      req.texture.light_azimuth = a->light[0];
      req.texture.light_elevation = a->light[1];
    }
    validate(req.texture, "--texture/--light");
    if (!a->rules.empty()) {
      req.rules = ReferenceRules{};
      if (a->rules != "none") {
        std::stringstream list(a->rules);
        for (std::string name; std::getline(list, name, ',');) setRule(req.rules, name, true);
      }
    }
    req.seed = common.seed;
    req.threads = common.threads;
    req.quiet = common.quiet;
    const PaintSummary summary = runPaint(req);
    if (!common.quiet) std::cout << summary.line << "\n";
  };
}

[[maybe_unused]] const bool paint_registered = registerCommand(
    {"paint", "Paint a photo with brush strokes along the designed field (Hertzmann 1998)", 20,
     setupPaint});

}  // namespace
}  // namespace vfd::cli
