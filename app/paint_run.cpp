#include "paint_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <iostream>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "design_run.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/painterly/blend_weight.hpp"
#include "vfd/painterly/painting_json.hpp"
#include "vfd/painterly/photo_design.hpp"

namespace vfd::cli {

using namespace vfd::painterly;

namespace {

std::string lowerExtension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

/// "author", "paper", or "custom" for a mix of rules.
std::string referenceName(const ReferenceRules& rules) {
  if (rules == rulesOf(Reference::Author)) return "author";
  if (rules == rulesOf(Reference::Paper)) return "paper";
  return "custom";
}

}  // namespace

StrokeGuide designStrokeGuide(const Design& design, const fs::path& design_file,
                              const fs::path& photo, int W, int H, Direction direction,
                              int threads) {
  StrokeGuide guide;
  guide.direction = direction;
  const std::vector<fs::path> named = {design.resolvedPath(), photo};
  const Design fitted =
      withFile(design_file, named, [&] { return fitDesignToPhoto(design, W, H, photo); });
  if (direction == Direction::Gradient) return guide;
  if (fitted.edits.empty()) {
    guide.field = withFile(design_file, named, [&] { return photoField(fitted, W, H, threads); });
  } else {
    // The design pipeline applies the edits (and analyses the result).
    const DesignRun run = runDesign(fitted, design_file, {threads, {}});
    SampleGridOptions so;
    so.threads = threads;
    guide.field = sampleFieldGrid(run.designed.field, W, H, so);
  }
  if (direction == Direction::Blend) guide.weight = elementWeight(fitted, W, H);
  return guide;
}

PaintSummary runPaint(const PaintRequest& req) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  requireInputFile(req.photo);
  const bool needDesign = req.direction != Direction::Gradient;
  if (needDesign && req.design.empty())
    throw InvalidInputError(std::string("--design is required with --direction ") +
                            toString(req.direction));

  // Inputs first: the photo, the design, their match; then the outputs.
  Design design;
  if (!req.design.empty()) design = loadDesignInput(req.design);
  std::vector<fs::path> inputs = req.other_inputs;
  inputs.push_back(req.photo);
  if (!req.design.empty()) {
    inputs.push_back(req.design);
    if (design.domain.kind != Domain::Kind::Plane) inputs.push_back(design.resolvedPath());
  }
  checkOutputs({req.output, req.strokes, req.report}, inputs);

  const ImageFileSpec spec = withFile(req.photo, {}, [&] { return readImageSpec(req.photo); });
  const int W = spec.width, H = spec.height;
  const std::string ext = lowerExtension(req.output);
  const bool alpha = spec.channels == 2 || spec.channels == 4;
  if (alpha && (ext == ".jpg" || ext == ".jpeg"))
    throw InvalidInputError(req.output.string() +
                            ": JPEG cannot keep the photo's alpha; write .png, .tif or .exr");
  ReadOptions ro;
  ro.encoding = Encoding::SRGB;  // Hertzmann's thresholds are on the sRGB 0-255 scale
  const auto decode = [&] {
    return withFile(req.photo, {}, [&] { return readImage(req.photo, ro); });
  };

  // The photo and the design's field: the field needs only the photo's size,
  // so with more than one thread the photo is decoded on a thread of its own
  // meanwhile (the decode is serial; the field's loops keep their threads, and
  // the system shares the cores among all of them). A bad photo is reported
  // before a bad design, as when they are taken one after the other.
  StrokeGuide guide;
  guide.direction = req.direction;
  Image photo;
  std::future<Image> decoded;
  if (!req.design.empty() && resolveThreads(req.threads) > 1) {
    try {
      decoded = std::async(std::launch::async, decode);
    } catch (const std::system_error&) {
      // No thread to be had: one after the other.
    }
  }
  if (decoded.valid()) {
    try {
      guide = designStrokeGuide(design, req.design, req.photo, W, H, req.direction, req.threads);
    } catch (...) {
      decoded.get();  // its error first
      throw;
    }
    photo = decoded.get();
  } else {
    photo = decode();
    if (!req.design.empty())
      guide = designStrokeGuide(design, req.design, req.photo, W, H, req.direction, req.threads);
  }
  if (photo.width != W || photo.height != H)
    throw IoError(req.photo.string() + ": the file changed while it was read");

  PaintOptions options;
  options.style = req.style;
  options.seed = req.seed;
  options.rules = req.rules;
  options.texture = req.texture;
  options.threads = req.threads;
  options.record_strokes = !req.strokes.empty();
  ProgressBar bar(req.quiet);
  options.progress = bar.callback();
  const Painting painting = paint(std::move(photo), guide, options);  // its storage reused
  bar.finish();

  WriteOptions wo;
  if (spec.depth == BitDepth::U16 && (ext == ".png" || ext == ".tif" || ext == ".tiff"))
    wo.depth = BitDepth::U16;
  writeImage(req.output, painting.image, wo);
  if (!req.strokes.empty()) writeTextAtomically(req.strokes, strokesJson(painting.strokes));

  PaintSummary out;
  out.width = W;
  out.height = H;
  out.layers = painting.layers;
  out.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  long long total = 0;
  for (const auto& l : painting.layers) total += l.strokes;
  {
    std::ostringstream s;
    s << req.photo.filename().string() << " " << W << "x" << H << ", " << req.style_name << ", "
      << toString(req.direction) << ": " << total << " strokes in " << painting.layers.size()
      << " layers, mean error "
      << (painting.layers.empty() ? 0.0 : painting.layers.back().mean_error);
    out.line = s.str();
  }
  if (!req.report.empty()) {
    nlohmann::json r = {{"photo", req.photo.string()},
                        {"size", {W, H}},
                        {"design", req.design.string()},
                        {"direction", toString(req.direction)},
                        {"style_name", req.style_name},
                        {"style", toJson(req.style)},
                        {"reference", referenceName(req.rules)},
                        {"author_rules", authorRuleList(req.rules)},
                        {"texture",
                         {{"strength", req.texture.strength},
                          {"light_azimuth", req.texture.light_azimuth},
                          {"light_elevation", req.texture.light_elevation}}},
                        {"seed", req.seed},
                        {"layers", layersJson(painting.layers)},
                        {"strokes", total},
                        {"milliseconds", out.milliseconds}};
    writeTextAtomically(req.report, r.dump(2) + "\n");
  }
  if (!req.quiet)
    for (size_t i = 0; i < painting.layers.size(); ++i)
      std::cerr << layerLine(static_cast<int>(i), painting.layers[i]) << "\n";
  return out;
}

}  // namespace vfd::cli
