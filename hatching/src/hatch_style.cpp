#include "vfd/hatching/hatch_style.hpp"

namespace vfd {

HatchStyle hatchStyle(HatchPreset preset) {
  HatchStyle s;  // the defaults are the pencil
  switch (preset) {
    case HatchPreset::Pencil:
      s.tone = {0.08, 1.0, 1.3};
      break;
    case HatchPreset::Ink:
      // Hard black strokes on white, no tooth, bold outlines.
      s.alpha = 0.04;
      s.noise_cell = 2.5;
      s.softness = 0.08;
      s.tone = {0.15, 1.0, 1.3};
      s.medium = {0.04f, 0.04f, 0.06f};
      s.paper = {1.0f, 1.0f, 1.0f};
      s.grain = 0.0;
      s.line_radius = 1.5;
      s.line_darkness = 1.0;
      s.cross_start = 0.5;
      break;
    case HatchPreset::Charcoal:
      // Broad soft strokes, strong tooth, smudged shading on toned paper.
      s.alpha = 0.07;
      s.step = 2.0;
      s.noise_cell = 4.0;
      s.softness = 0.6;
      s.tone = {0.05, 1.0, 1.4};
      s.medium = {0.11f, 0.1f, 0.1f};
      s.paper = {0.95f, 0.93f, 0.89f};
      s.grain = 0.85;
      s.grain_scale = 4.0;
      s.line_radius = 2.2;
      s.line_darkness = 0.95;
      s.cross_start = 0.65;
      s.smudge = 0.35;
      break;
  }
  return s;
}

std::string toString(HatchPreset preset) {
  switch (preset) {
    case HatchPreset::Pencil:
      return "pencil";
    case HatchPreset::Ink:
      return "ink";
    case HatchPreset::Charcoal:
      return "charcoal";
  }
  return "pencil";
}

}  // namespace vfd
