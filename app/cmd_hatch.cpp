// vfd hatch [MESH] --design D.json (a mesh, plane or photo domain) -o OUT.png [--size WxH] [--view
// az,el[,dist]] [--steps N]
//           [--preset pencil|ink|charcoal] [--cross] [--frames DIR --count N]
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "hatch_run.hpp"

namespace vfd::cli {
namespace {

struct HatchArgs {
  HatchRequest request;
  std::string size = "1024x1024";
  std::string view;
};

/// Parses --size "WxH" (positive integers). Throws InvalidInputError.
void parseSize(const std::string& text, HatchOptions& o) {
  const size_t x = text.find_first_of("xX");
  auto number = [&](const std::string& s) {
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (s.empty() || used != s.size() || v <= 0 || v > 16384)
      throw InvalidInputError("--size: \"" + text +
                              "\" must be WxH with whole numbers from 1 to 16384");
    return v;
  };
  if (x == std::string::npos)
    throw InvalidInputError("--size: \"" + text + "\" must be WxH, e.g. 1024x1024");
  o.width = number(text.substr(0, x));
  o.height = number(text.substr(x + 1));
}

Action setupHatch(CLI::App& sub, const CommonOptions& common) {
  auto a = std::make_shared<HatchArgs>();
  HatchRequest& r = a->request;
  sub.add_option("MESH", r.mesh, "Mesh to hatch (replaces the design's domain mesh)");
  sub.add_option("--design", r.design,
                 "Design document (JSON); a plane or photo domain is hatched flat")
      ->required();
  sub.add_option("-o,--output", r.output, "The still picture (.png)");
  sub.add_option("--size", a->size,
                 "Picture size WxH in pixels (a plane: default 1024 on its longer side, in its "
                 "aspect; the plane fits in the picture, centred)")
      ->default_str("1024x1024");
  sub.add_option("--view", a->view,
                 "The view as azimuth,elevation[,distance] (degrees about +y from +z, above the "
                 "xz-plane; distance in bounding-box diagonals; default 0,0: down -z, fit)");
  sub.add_option("--steps", r.options.steps,
                 "IBFV advection steps of the still, each way (and warm-up of --frames)")
      ->default_val(64);
  const std::map<std::string, HatchPreset> presets = {{"pencil", HatchPreset::Pencil},
                                                      {"ink", HatchPreset::Ink},
                                                      {"charcoal", HatchPreset::Charcoal}};
  sub.add_option("--preset", r.preset, "Look: pencil, ink or charcoal")
      ->transform(CLI::CheckedTransformer(presets, CLI::ignore_case))
      ->default_str("pencil");
  sub.add_flag("--cross", r.options.cross,
               "Cross-hatch the darkest tones along the perpendicular field");
  sub.add_option("--frames", r.frames,
                 "Write an animated flow sequence into this folder (frame_0000.png, ...)");
  sub.add_option("--count", r.count, "Number of frames for --frames");
  sub.footer(
      "Hatches the mesh along the designed field (its edits applied) by image based flow\n"
      "visualisation on the surface (van Wijk 2002, 2003): tone from a key light at the\n"
      "upper left, silhouette and crease lines, paper grain (paper \xc2\xa7"
      "7.2, Fig. 21). A plane or photo domain is hatched flat, seen from above, filling\n"
      "the picture; streaks run on past its edges as if the field went on beyond them.");
  return [a, &common, &sub] {
    HatchRequest req = a->request;
    parseSize(a->size, req.options);
    req.default_size = sub.count("--size") == 0;
    req.view_given = !a->view.empty();
    if (!a->view.empty()) req.options.camera = parseView(a->view);
    req.options.style = hatchStyle(req.preset);
    req.seed = common.seed;
    req.threads = common.threads;
    req.quiet = common.quiet;
    const HatchSummary summary = runHatch(req);
    if (!common.quiet) std::cout << summary.line << "\n";
  };
}

[[maybe_unused]] const bool hatch_registered = registerCommand(
    {"hatch", "Hatch a mesh in pencil, ink or charcoal along the designed field (IBFV)", 30,
     setupHatch});

}  // namespace
}  // namespace vfd::cli
