#include "gl/flow_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace vfd::studio {

namespace {

// A quad over the unit square from gl_VertexID (no vertex buffer), placed by
// `mode`: 0 the whole target (advection), 1 the domain through the view.
const char* const kQuadVertex = R"(#version 330 core
uniform int place;
uniform vec2 size;      // domain, document units
uniform float scale;    // view: window pixels per unit
uniform vec2 offset;    // view: window pixel of the document origin
uniform vec2 viewport;  // window pixels
out vec2 uv;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  uv = corner;
  if (place == 0) {
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
  } else {
    // Document y down, window y down, NDC y up.
    vec2 px = offset + scale * (corner * size);
    gl_Position = vec4(px.x / viewport.x * 2.0 - 1.0, 1.0 - px.y / viewport.y * 2.0, 0.0, 1.0);
  }
}
)";

// Texture rows are stored top row first, so uv.y grows downwards like the
// document's y, and so do the field's vectors.
const char* const kAdvectFragment = R"(
in vec2 uv;
out float value;
uniform sampler2D previous;
uniform sampler2D velocity;  // (vx, vy, valid, 0)
uniform vec2 texel;          // uv size of one texel of F
uniform float step_texels, alpha, slow, cell, patterns;
uniform int frame;
uniform uint seed;
void main() {
  vec4 v = texture(velocity, uv);
  if (v.z < 0.5) { value = 0.0; return; }
  float len = length(v.xy);
  vec2 d = len >= slow ? v.xy / len : v.xy / slow;
  vec2 source = uv - d * step_texels * texel;
  bool on_domain = texture(velocity, source).z > 0.999;
  float before = texture(previous, on_domain ? source : uv).r;
  float noise = flowNoise(gl_FragCoord.xy, cell, frame, patterns, seed);
  value = (1.0 - alpha) * before + alpha * noise;
}
)";

const char* const kCompositeFragment = R"(#version 330 core
in vec2 uv;
out vec4 colour;
uniform sampler2D flow;
uniform sampler2D photo;
uniform int has_photo, animated;
uniform float contrast, photo_mix;
void main() {
  float g = clamp(0.5 + (texture(flow, uv).r - 0.5) * contrast, 0.0, 1.0);
  vec3 base = has_photo == 1 ? texture(photo, uv).rgb : vec3(0.5);
  if (animated == 0) { colour = vec4(base, 1.0); return; }
  vec3 c = has_photo == 1 ? base * (1.0 - photo_mix + photo_mix * g)
                          : vec3(0.08 + 0.86 * g);
  colour = vec4(c, 1.0);
}
)";

}  // namespace

const char* flowNoiseGlsl() {
  return R"(
uint mixBits(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}
// The noise N(x, t) at a fragment: a square wave in time per cell of `cell`
// pixels, with a hashed phase per cell and seed.
float flowNoise(vec2 fragment, float cell, int frame, float patterns, uint seed) {
  uvec2 c = uvec2(floor(fragment / cell));
  float phase = float(mixBits(mixBits(c.x * 0x9E3779B1u ^ seed) ^ (c.y * 0x85EBCA77u)) >> 24) / 256.0;
  return fract(float(frame) / patterns + phase) >= 0.5 ? 1.0 : 0.0;
}
)";
}

void setFlowNoiseUniforms(const GlProgram& program, int frame, const FlowSettings& s) {
  glUniform1f(program.uniform("alpha"), s.alpha);
  glUniform1f(program.uniform("cell"), s.noise_cell);
  glUniform1f(program.uniform("patterns"), static_cast<float>(s.patterns));
  glUniform1i(program.uniform("frame"), frame);
  glUniform1ui(program.uniform("seed"), s.seed);
}

FlowRenderer::FlowRenderer()
    : advect_(kQuadVertex,
              (std::string("#version 330 core\n") + flowNoiseGlsl() + kAdvectFragment).c_str(),
              "flow advection"),
      composite_(kQuadVertex, kCompositeFragment, "flow composite") {
  glGenVertexArrays(1, &vao_);
  glGenFramebuffers(1, &fbo_);
}

FlowRenderer::~FlowRenderer() {
  glDeleteTextures(2, flow_);
  glDeleteTextures(1, &velocity_);
  glDeleteTextures(1, &photo_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteVertexArrays(1, &vao_);
}

void FlowRenderer::setDomain(const Vec2& size, int texels) {
  size_ = size;
  const double longer = std::max(size.x(), size.y());
  width_ = std::max(1, static_cast<int>(std::lround(texels * size.x() / longer)));
  height_ = std::max(1, static_cast<int>(std::lround(texels * size.y() / longer)));
  glDeleteTextures(2, flow_);
  const std::vector<float> half(static_cast<std::size_t>(width_) * height_, 0.5f);
  for (GLuint& t : flow_)
    t = makeTexture(GL_R16F, width_, height_, GL_RED, GL_FLOAT, half.data(), GL_LINEAR);
  current_ = 0;
}

void FlowRenderer::setField(const FieldGrid& grid, double median) {
  std::vector<float> texels(static_cast<std::size_t>(grid.width) * grid.height * 4, 0.0f);
  for (std::size_t k = 0; k < grid.data.size(); ++k) {
    texels[4 * k + 0] = grid.data[k].x();
    texels[4 * k + 1] = grid.data[k].y();
    texels[4 * k + 2] = grid.valid[k] ? 1.0f : 0.0f;
  }
  if (velocity_ != 0) glDeleteTextures(1, &velocity_);
  velocity_ =
      makeTexture(GL_RGBA16F, grid.width, grid.height, GL_RGBA, GL_FLOAT, texels.data(), GL_LINEAR);
  median_ = static_cast<float>(median);
}

void FlowRenderer::setPhoto(const Image& photo) {
  if (photo_ != 0) glDeleteTextures(1, &photo_);
  photo_ = 0;
  if (photo.empty()) return;
  std::vector<unsigned char> rgb(static_cast<std::size_t>(photo.width) * photo.height * 3);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = photo.at(x, y, photo.channels >= 3 ? c : 0);
        rgb[(static_cast<std::size_t>(y) * photo.width + x) * 3 + c] =
            static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
      }
  photo_ = makeTexture(GL_RGB8, photo.width, photo.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data(),
                       GL_LINEAR);
}

void FlowRenderer::advance(int frame, const FlowSettings& s) {
  if (velocity_ == 0 || width_ == 0) return;
  GLint previous_fbo = 0, previous_viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
  glGetIntegerv(GL_VIEWPORT, previous_viewport);
  const int next = 1 - current_;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, flow_[next], 0);
  glViewport(0, 0, width_, height_);
  glDisable(GL_BLEND);
  glUseProgram(advect_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, flow_[current_]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, velocity_);
  glUniform1i(advect_.uniform("previous"), 0);
  glUniform1i(advect_.uniform("velocity"), 1);
  glUniform1i(advect_.uniform("place"), 0);
  glUniform2f(advect_.uniform("texel"), 1.0f / width_, 1.0f / height_);
  glUniform1f(advect_.uniform("step_texels"), s.step);
  setFlowNoiseUniforms(advect_, frame, s);
  glUniform1f(advect_.uniform("slow"), std::max(1e-20f, s.slow_share * median_));
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  current_ = next;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
  glViewport(previous_viewport[0], previous_viewport[1], previous_viewport[2],
             previous_viewport[3]);
  glActiveTexture(GL_TEXTURE0);
}

void FlowRenderer::draw(const PlaneView& view, const Vec2& viewport, bool animated,
                        const FlowSettings& s) {
  if (width_ == 0) return;
  glUseProgram(composite_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, flow_[current_]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, photo_);
  glUniform1i(composite_.uniform("flow"), 0);
  glUniform1i(composite_.uniform("photo"), 1);
  glUniform1i(composite_.uniform("place"), 1);
  glUniform2f(composite_.uniform("size"), static_cast<float>(size_.x()),
              static_cast<float>(size_.y()));
  glUniform1f(composite_.uniform("scale"), static_cast<float>(view.scale()));
  glUniform2f(composite_.uniform("offset"), static_cast<float>(view.offset().x()),
              static_cast<float>(view.offset().y()));
  glUniform2f(composite_.uniform("viewport"), static_cast<float>(viewport.x()),
              static_cast<float>(viewport.y()));
  glUniform1i(composite_.uniform("has_photo"), photo_ != 0 ? 1 : 0);
  glUniform1i(composite_.uniform("animated"), animated && velocity_ != 0 && median_ > 0 ? 1 : 0);
  glUniform1f(composite_.uniform("contrast"), s.contrast);
  glUniform1f(composite_.uniform("photo_mix"), s.photo_mix);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace vfd::studio
