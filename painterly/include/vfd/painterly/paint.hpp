#pragma once
// Layered painting with curved brush strokes (Hertzmann 1998), the stroke
// directions taken from a designed field (paper §7.1), from the photo's
// gradient as in Hertzmann, or a blend of the two.
//
// For each brush radius R, coarse to fine: the reference is the photo blurred
// with sigma = f_sigma*R; the image is cut into square cells of
// g = max(round(f_g*R), 1) pixels; the per-pixel error is the Euclidean RGB
// distance (0-255 scale) between the canvas before the layer and the reference
// (an unpainted pixel is infinitely far); a cell whose summed error exceeds
// T*(cell area) gets one stroke started at its largest-error pixel (the
// unpainted pixel nearest the cell centre when it has any). A stroke gets
// control points R apart along the stroke direction, the direction filtered
// as d = fc*d + (1-fc)*d_prev after flipping d to agree with d_prev; it ends
// when the direction vanishes, the next point would leave the photo, after
// maxL added points, or - once it has more than minL points - where the
// reference is closer to the canvas than to the stroke colour. All strokes of a
// layer are made against the canvas as it was before the layer, then painted
// in a seeded random order as cubic B-splines (ends interpolated) with an
// antialiased round brush of radius R and opacity alpha.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vfd/core/field/field_grid.hpp"
#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/progress.hpp"
#include "vfd/images/image.hpp"
#include "vfd/painterly/paint_texture.hpp"
#include "vfd/painterly/reference.hpp"
#include "vfd/painterly/style.hpp"

namespace vfd::painterly {

enum class Direction {
  Field,     ///< the designed field
  Gradient,  ///< perpendicular to the luminance gradient (Sobel) of the layer's reference
  Blend,     ///< normalize(w*field + (1-w)*gradient normal), w per pixel (StrokeGuide::weight)
};

/// "field", "gradient", "blend"; directionFromString throws InvalidInputError.
const char* toString(Direction d);
Direction directionFromString(const std::string& name);

/// What steers the strokes.
struct StrokeGuide {
  Direction direction = Direction::Field;
  /// The designed field sampled on the photo's pixels (Field and Blend): the
  /// photo's width x height; its direction is used, its magnitude only to tell
  /// where it vanishes (|v| <= 1e-6 * max |v|, or a sample outside the domain).
  FieldGrid field;
  /// Blend only: width*height weights in [0, 1] of the field against the
  /// gradient normal, row-major (see elementWeight in blend_weight.hpp).
  std::vector<float> weight;
};

struct PaintOptions {
  PaintStyle style;
  /// Seeds the stroke order and the colour jitter; the same seed gives the
  /// same bytes whatever `threads` is.
  std::uint64_t seed = 1;
  /// Worker threads (0 = all cores). Does not change the result.
  int threads = 0;
  /// Colour of the bare canvas (RGB in [0, 1]); it shows through strokes with
  /// opacity < 1 on the first layer (not with the author's canvas rule).
  std::array<float, 3> canvas{1.0f, 1.0f, 1.0f};
  /// Which of the author's definitions replace the paper's (reference.hpp);
  /// none by default: the paper's formulas as described above.
  ReferenceRules rules;
  /// Paint texture: stroke heights and lighting (paint_texture.hpp); off by
  /// default. The layers' figures are those of the flat painting.
  PaintTexture texture;
  /// Keep every stroke in Painting::strokes (memory: ~8 bytes per point).
  bool record_strokes = false;
  /// Called with the fraction done of the current layer and a label
  /// "layer i/n (radius R)"; possibly from worker threads, never concurrently.
  ProgressFn progress;
  /// Polled at each layer's start, per cell row (or column) while the layer's
  /// strokes are made and per block (band) while they are composited: once
  /// set, paint() throws CancelledError after at most one row of cells' strokes
  /// or one block per worker. Null: never.
  const CancelFlag* cancel = nullptr;
};

/// One painted stroke, in photo pixel coordinates (x right, y down).
struct Stroke {
  int layer = 0;
  float radius = 0;
  /// Painted colour (after jitter), RGB on the 0-255 scale.
  std::array<float, 3> color{};
  /// Control points in painting order (the first is the start point).
  std::vector<Eigen::Vector2f> points;
};

/// Figures of one layer.
struct LayerStats {
  double radius = 0;
  int grid_step = 0;      ///< cell side in pixels
  int cells = 0;          ///< cells of the layer's grid
  int strokes = 0;        ///< strokes painted (one per cell over the threshold)
  double cell_share = 0;  ///< strokes / cells
  double mean_control_points = 0;
  /// Mean Euclidean RGB distance (0-255) of the canvas to the unblurred photo
  /// after the layer.
  double mean_error = 0;
  /// Pixels that no stroke has fully covered yet (after the layer).
  long long uncovered_pixels = 0;
  double milliseconds = 0;
};

struct Painting {
  /// RGB, or RGBA with the photo's alpha when the photo has alpha; the same
  /// encoding as the photo; samples in [0, 1].
  Image image;
  std::vector<LayerStats> layers;
  /// Every stroke, layer by layer in painting order (record_strokes only).
  std::vector<Stroke> strokes;
};

/// Paints `photo` (1-4 channels: grey is painted as RGB; alpha is copied).
/// Throws InvalidInputError when the photo is empty, the style is invalid, or
/// the guide does not match the photo (field size, weight size).
Painting paint(const Image& photo, const StrokeGuide& guide, const PaintOptions& options);
/// The same painting, byte for byte; an RGB photo's pixel storage becomes the
/// painting's (one image-sized buffer less to fault in: 13 MB at 1280x850,
/// 100 MB at 3840x2160). The photo is left valid but unspecified.
Painting paint(Image&& photo, const StrokeGuide& guide, const PaintOptions& options);

}  // namespace vfd::painterly
