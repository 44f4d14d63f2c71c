#pragma once
// The `vfd paint` pipeline, shared by `vfd paint` and `vfd demo`: read the
// photo, fit the design to it, sample the designed field on its pixels, paint,
// and write the painting, the strokes and the report.
#include <cstdint>
#include <filesystem>
#include <string>

#include "vfd/core/document/design.hpp"
#include "vfd/core/utilities/progress.hpp"
#include "vfd/painterly/paint.hpp"
#include "vfd/painterly/style.hpp"

namespace vfd::cli {

struct PaintRequest {
  std::filesystem::path photo;
  /// Design document (required unless direction is Gradient).
  std::filesystem::path design;
  std::filesystem::path output;
  std::filesystem::path strokes;  ///< empty: not written
  std::filesystem::path report;   ///< empty: not written
  /// Further inputs the outputs must not overwrite (e.g. a preset file).
  std::vector<std::filesystem::path> other_inputs;
  painterly::Direction direction = painterly::Direction::Field;
  painterly::PaintStyle style;
  /// The author's rules in use (rulesOf(Reference::Author) is his implementation).
  painterly::ReferenceRules rules;
  /// Paint texture (off by default).
  painterly::PaintTexture texture;
  std::string style_name = "impressionist";
  std::uint64_t seed = 1;
  int threads = 0;
  /// No progress bar, no per-layer lines on stderr.
  bool quiet = false;
};

struct PaintSummary {
  int width = 0, height = 0;
  std::vector<painterly::LayerStats> layers;
  double milliseconds = 0;
  /// One line: "<photo> WxH, <style>, <direction>: N strokes in L layers, mean error E".
  std::string line;
};

/// The stroke guide `vfd paint` makes for `design` (read from `design_file`)
/// on a W x H photo: the design fitted to the photo (fitDesignToPhoto), its
/// field on the photo's pixels (edits applied through runDesign when it has
/// any) and, for Blend, the element weights. Throws as runPaint does.
painterly::StrokeGuide designStrokeGuide(const Design& design,
                                         const std::filesystem::path& design_file,
                                         const std::filesystem::path& photo, int W, int H,
                                         painterly::Direction direction, int threads);

/// Runs the request. All input checks (photo, design, domain/photo match,
/// outputs) happen before painting, so a bad input leaves no output file.
/// Throws InvalidInputError/IoError (exit 2) naming the file, or the run-time
/// errors of the modules.
PaintSummary runPaint(const PaintRequest& request);

}  // namespace vfd::cli
