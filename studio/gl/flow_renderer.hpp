#pragma once
// Image based flow visualisation on the GPU (van Wijk 2002), the equations of
// hatching/ibfv.hpp in GLSL 330: a texture F over the domain is advected one
// step per frame along the field and blended with a time-periodic noise,
//   F_{t+1}(x) = (1 - alpha) F_t(x - step d(x)) + alpha N(x, t),
// d the field's direction (slowed where it is shorter than slow_share of the
// median, so singularities show no streaks), N a square wave per noise cell
// with a random phase (`patterns` steps per period). Outside the domain F is
// 0; a source point off the domain re-seeds (reads the pixel itself). On a
// plane or photo F lives in document space (its texels cover the domain), so
// panning and zooming keep the streaks. `t` is the frame number, so a given
// seed and frame count give the same picture.
#include <cstdint>

#include "gl/gl_api.hpp"
#include "gl/gl_program.hpp"
#include "vfd/core/field/field_grid.hpp"
#include "vfd/images/image.hpp"
#include "vfd/studio/plane_view.hpp"

namespace vfd::studio {

struct FlowSettings {
  float alpha = 0.08f;
  /// Advection per step, in texels of F.
  float step = 1.5f;
  /// Noise cell size in texels of F.
  float noise_cell = 1.5f;
  int patterns = 32;
  float slow_share = 0.05f;
  /// Contrast stretch of F about its mean 0.5.
  float contrast = 3.5f;
  /// Photo domains: how much the flow darkens the photo (0: photo only).
  float photo_mix = 0.45f;
  std::uint32_t seed = 1;
};

/// GLSL 330 source (after a shader's #version and #extension lines) defining
/// `float flowNoise(vec2 fragment, float cell, int frame, float patterns, uint seed)`,
/// the noise N(x, t) both flow views inject.
const char* flowNoiseGlsl();
/// Sets the uniforms of the advection step (`alpha`, `cell`, `patterns`,
/// `frame`, `seed`) on the bound `program`.
void setFlowNoiseUniforms(const GlProgram& program, int frame, const FlowSettings& settings);

class FlowRenderer {
 public:
  FlowRenderer();
  ~FlowRenderer();
  FlowRenderer(const FlowRenderer&) = delete;
  FlowRenderer& operator=(const FlowRenderer&) = delete;

  /// A plane/photo domain of `size` document units; F gets `texels` along the
  /// longer side. Resets the texture.
  void setDomain(const Vec2& size, int texels);
  /// The field to advect along (vectors in grid pixels, y down) and the median
  /// length of its valid vectors.
  void setField(const FieldGrid& grid, double median);
  /// The photo under the flow (sRGB-encoded RGB or grey); empty: none.
  void setPhoto(const Image& photo);
  /// One advection step at frame `frame`.
  void advance(int frame, const FlowSettings& settings);
  /// Draws the domain through `view` into the bound framebuffer of
  /// `viewport` pixels; `animated` false draws it flat (grey or the photo).
  void draw(const PlaneView& view, const Vec2& viewport, bool animated,
            const FlowSettings& settings);
  bool hasField() const { return velocity_ != 0; }

 private:
  GlProgram advect_, composite_;
  GLuint vao_ = 0, fbo_ = 0;
  GLuint flow_[2] = {0, 0};
  GLuint velocity_ = 0, photo_ = 0;
  int width_ = 0, height_ = 0, current_ = 0;
  float median_ = 1.0f;
  Vec2 size_ = Vec2::Ones();
};

}  // namespace vfd::studio
