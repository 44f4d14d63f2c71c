#pragma once
// JSON views of a painting for analysis: the strokes file of `vfd paint
// --strokes` and the per-layer figures of its report.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "vfd/painterly/paint.hpp"

namespace vfd::painterly {

/// {"strokes": [{"layer": 0, "radius": 8, "color": [r, g, b], "points": [[x, y], ...]}, ...]}
/// with colours on the 0-255 scale and points in photo pixels (x right, y
/// down), strokes and points in painting order. Written directly as text
/// (a 4K painting has a few hundred thousand strokes).
std::string strokesJson(const std::vector<Stroke>& strokes);

/// [{"radius", "grid_step", "cells", "strokes", "cell_share",
///   "mean_control_points", "mean_error", "uncovered_pixels", "milliseconds"}, ...]
nlohmann::json layersJson(const std::vector<LayerStats>& layers);

/// One line per layer for stderr, e.g.
/// "layer 1 radius 8: 1234 strokes, 100.0% of 1234 cells, mean error 23.4".
std::string layerLine(int index, const LayerStats& layer);

}  // namespace vfd::painterly
