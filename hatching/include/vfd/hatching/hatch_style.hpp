#pragma once
// The looks of `vfd hatch`: the IBFV streak parameters, the tone ramp, the
// drawing medium's colour on its paper, grain and lines, gathered per preset.
// Lengths are in pixels: like a real pencil, a stroke is as wide on a small
// picture as on a large one.
#include <string>

#include "vfd/hatching/tone.hpp"
#include "vfd/render/rgb.hpp"

namespace vfd {

enum class HatchPreset { Pencil, Ink, Charcoal };

struct HatchStyle {
  /// IBFV: noise blend per step, advection per step and noise cell (pixels):
  /// streaks are about step / alpha long and noise_cell wide.
  double alpha = 0.05;
  double step = 1.5;
  double noise_cell = 2.0;
  /// Period of the noise in steps. Much longer than the 1 / alpha steps a
  /// pixel remembers, so each still averages a nearly fixed noise along its
  /// streak (a LIC-like texture); near 2 / alpha the square wave would show
  /// as blotches.
  int patterns = 128;
  /// Width of the threshold from tone to stroke (0: hard-edged strokes as
  /// ink, larger: soft graphite); the mean darkness of a region is its tone.
  double softness = 0.45;
  ToneOptions tone;
  /// The medium and the paper (sRGB).
  Rgb medium{0.27f, 0.27f, 0.29f};
  Rgb paper{0.985f, 0.98f, 0.965f};
  /// How strongly the paper's tooth breaks up strokes (0: not at all) and the
  /// size of its grain (pixels).
  double grain = 0.55;
  double grain_scale = 5.0;
  /// Silhouette and crease lines: half-width (pixels) and darkness.
  double line_radius = 1.0;
  double line_darkness = 0.8;
  /// Cross-hatching (with --cross) starts at this tone.
  double cross_start = 0.6;
  /// Share of the tone laid down as smudged, stroke-free shading (charcoal).
  double smudge = 0.0;
};

/// The style of a preset.
HatchStyle hatchStyle(HatchPreset preset);

/// "pencil", "ink", "charcoal".
std::string toString(HatchPreset preset);

}  // namespace vfd
