#include "gl/mesh_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/render/display_field.hpp"

namespace vfd::studio {

namespace {

// The camera of render's rasteriser as a GL projection: eye space (right,
// up, forward), pixels = focal * (x, y) / z about the view's centre (GL rows
// count upwards, so window y down becomes NDC y up), depth between the near
// and far planes.
const char* const kCameraGlsl = R"(#version 330 core
uniform vec3 eye, right, up, forward;
uniform float focal, near_z, far_z;
uniform vec2 viewport;
vec4 clipOf(vec3 p, out float z) {
  vec3 d = p - eye;
  z = dot(d, forward);
  float a = (far_z + near_z) / (far_z - near_z), b = -2.0 * far_z * near_z / (far_z - near_z);
  return vec4(2.0 * focal * dot(d, right) / viewport.x, 2.0 * focal * dot(d, up) / viewport.y,
              a * z + b, z);
}
)";

const char* const kGeometryVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 vector;
uniform float slow;
out vec2 offset;  // advection per unit step in pixels, GL rows upwards
out vec3 n;
out float z;
void main() {
  gl_Position = clipOf(position, z);
  // Camera::projectVector: the derivative of the projection along the vector.
  vec3 d = position - eye;
  float x = dot(d, right), y = dot(d, up);
  float dx = dot(vector, right), dy = dot(vector, up), dz = dot(vector, forward);
  vec2 screen = focal * vec2(dx * z - x * dz, dy * z - y * dz) / (z * z);
  float len = length(vector);
  // One pixel per step for a vector facing the camera, less where it is
  // foreshortened, proportionally less below `slow`.
  offset = len > 0.0 ? screen * (z / (focal * len)) * min(1.0, len / slow) : vec2(0.0);
  n = normal;
}
)";

const char* const kGeometryFragment = R"(#version 330 core
in vec2 offset;
in vec3 n;
in float z;
out vec4 surface;  // (offset, shade, eye depth); depth 0: no surface
uniform vec3 forward, key;
void main() {
  vec3 m = normalize(n);
  if (dot(m, forward) > 0.0) m = -m;  // lit from the side the eye sees
  float shade = 0.2 + 0.5 * max(0.0, -dot(m, forward)) + 0.4 * max(0.0, dot(m, key));
  surface = vec4(offset, min(shade, 1.0), z);
}
)";

const char* const kMeshQuadVertex = R"(#version 330 core
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

// F is stored with the eye depth of its pixel, (F, depth), so one fetch per
// corner tells both the corner's value and whether it is on the pixel's
// surface (the depth is that of the frame F was advected in: after a camera
// move the first step re-seeds where the surface moved).
const char* const kMeshAdvectFragment = R"(
out vec2 value;
uniform sampler2D previous, surface;
uniform float step_px, alpha, cell, patterns, tolerance;
uniform int frame;
uniform uint seed;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 s = texelFetch(surface, p, 0);
  if (s.w <= 0.0) { value = vec2(0.0); return; }
  // Bilinear from the corners on the same surface as the pixel only.
  vec2 q = gl_FragCoord.xy - step_px * s.xy - 0.5;
  vec2 base = floor(q), f = q - base;
  ivec2 b = ivec2(base), top = textureSize(previous, 0) - 1;
  vec2 c00 = texelFetch(previous, clamp(b, ivec2(0), top), 0).rg;
  vec2 c10 = texelFetch(previous, clamp(b + ivec2(1, 0), ivec2(0), top), 0).rg;
  vec2 c01 = texelFetch(previous, clamp(b + ivec2(0, 1), ivec2(0), top), 0).rg;
  vec2 c11 = texelFetch(previous, clamp(b + ivec2(1, 1), ivec2(0), top), 0).rg;
  vec4 depths = vec4(c00.y, c10.y, c01.y, c11.y), values = vec4(c00.x, c10.x, c01.x, c11.x);
  vec4 w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  w *= step(abs(depths - s.w), vec4(tolerance * s.w));
  float weights = dot(w, vec4(1.0));
  float before = weights > 1e-4 ? dot(w, values) / weights : texelFetch(previous, p, 0).r;
  value = vec2((1.0 - alpha) * before + alpha * flowNoise(gl_FragCoord.xy, cell, frame, patterns, seed),
               s.w);
}
)";

const char* const kMeshCompositeFragment = R"(#version 330 core
out vec4 colour;
uniform sampler2D flow, surface;
uniform int animated;
uniform float contrast;
uniform vec2 origin;  // of the view in the target, GL pixels
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy - origin);
  vec4 s = texelFetch(surface, p, 0);
  if (s.w <= 0.0) discard;
  vec3 base = vec3(0.93, 0.91, 0.87) * s.z;
  float g = clamp(0.5 + (texelFetch(flow, p, 0).r - 0.5) * contrast, 0.0, 1.0);
  colour = vec4(animated == 1 ? base * (0.2 + 0.8 * g) : base, 1.0);
}
)";

// Overlays: quads expanded in screen space around world points. Lines are
// kept per fragment where they lie on the visible surface; markers where
// their centre is visible (a disc on a slope is not cut by the surface).
const char* const kOverlayVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 offset_px;
layout(location = 2) in vec4 colour_in;
layout(location = 3) in vec3 local_in;  // (x, y in [-1, 1], shape)
out vec4 tint;
out vec3 local;
out float z;
flat out vec2 centre;
flat out float centre_z;
void main() {
  vec4 clip = clipOf(position, z);
  centre = (clip.xy / clip.w * 0.5 + 0.5) * viewport;
  centre_z = z;
  clip.xy += offset_px * 2.0 / viewport * clip.w;
  clip.z = 0.0;
  gl_Position = clip;
  tint = colour_in;
  local = local_in;
}
)";

const char* const kOverlayFragment = R"(#version 330 core
in vec4 tint;
in vec3 local;
in float z;
flat in vec2 centre;
flat in float centre_z;
out vec4 colour;
uniform sampler2D surface;
uniform float tolerance;
uniform vec2 origin;
void main() {
  int shape = int(local.z + 0.5);
  vec3 rim = vec3(0.08);
  if (shape == 0) {  // line
    float depth = texelFetch(surface, ivec2(gl_FragCoord.xy - origin), 0).w;
    if (depth <= 0.0 || z > depth * (1.0 + tolerance)) discard;
    colour = tint;
    return;
  }
  ivec2 c = clamp(ivec2(centre), ivec2(0), textureSize(surface, 0) - 1);
  float depth = texelFetch(surface, c, 0).w;
  if (depth <= 0.0 || centre_z > depth * (1.0 + tolerance)) discard;
  float r = length(local.xy), m = max(abs(local.x), abs(local.y));
  if (shape == 1) {  // disc with a dark rim
    if (r > 1.0) discard;
    colour = vec4(r > 0.76 ? rim : tint.rgb, 1.0);
  } else if (shape == 2) {  // box outline
    if (m < 0.55) discard;
    colour = vec4(m > 0.85 || m < 0.66 ? rim : tint.rgb, 1.0);
  } else {  // ring
    if (r > 1.0 || r < 0.62) discard;
    colour = vec4(r > 0.88 || r < 0.72 ? rim : tint.rgb, 1.0);
  }
}
)";

std::string withCamera(const char* body) {
  return std::string(kCameraGlsl) + body;
}

std::string withNoise(const char* body) {
  return std::string("#version 330 core\n") + flowNoiseGlsl() + body;
}

/// Eye-depth share within which neighbours are on the same surface (the CPU
/// IBFV's depth_tolerance), and within which an overlay counts as on it.
constexpr float kDepthTolerance = 0.02f;
constexpr float kOverlayTolerance = 0.012f;

struct OverlayVertex {
  float position[3];
  float offset[2];
  float colour[4];
  float local[3];
};

bool sameCamera(const Camera& a, const Camera& b) {
  return a.width == b.width && a.height == b.height && a.eye == b.eye && a.forward == b.forward &&
         a.up == b.up && a.focal == b.focal;
}

GLuint upload(GLenum target, const void* data, std::size_t bytes, GLenum usage) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(target, b);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, usage);
  return b;
}

}  // namespace

MeshRenderer::MeshRenderer()
    : geometry_(withCamera(kGeometryVertex).c_str(), kGeometryFragment, "mesh geometry"),
      advect_(kMeshQuadVertex, withNoise(kMeshAdvectFragment).c_str(), "mesh flow advection"),
      composite_(kMeshQuadVertex, kMeshCompositeFragment, "mesh composite"),
      overlay_(withCamera(kOverlayVertex).c_str(), kOverlayFragment, "mesh overlay") {
  glGenVertexArrays(1, &mesh_vao_);
  glGenVertexArrays(1, &quad_vao_);
  glGenVertexArrays(1, &overlay_vao_);
  glGenFramebuffers(1, &geometry_fbo_);
  glGenFramebuffers(1, &flow_fbo_);
}

MeshRenderer::~MeshRenderer() {
  const GLuint buffers[] = {positions_, normals_, vectors_, indices_, overlay_buffer_};
  glDeleteBuffers(5, buffers);
  const GLuint textures[] = {surface_, flow_[0], flow_[1]};
  glDeleteTextures(3, textures);
  glDeleteRenderbuffers(1, &depth_rb_);
  const GLuint fbos[] = {geometry_fbo_, flow_fbo_};
  glDeleteFramebuffers(2, fbos);
  const GLuint vaos[] = {mesh_vao_, quad_vao_, overlay_vao_};
  glDeleteVertexArrays(3, vaos);
}

void MeshRenderer::setMesh(const Mesh& mesh) {
  const int n = mesh.numVertices();
  std::vector<float> positions(3 * static_cast<std::size_t>(n)), normals(positions.size());
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      positions[3 * v + k] = static_cast<float>(mesh.position(v)[k]);
      normals[3 * v + k] = static_cast<float>(mesh.vertexNormal(v)[k]);
    }
  std::vector<GLuint> indices;
  indices.reserve(3 * static_cast<std::size_t>(mesh.numFaces()));
  for (const auto& f : mesh.faces())
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<GLuint>(f[k]));
  const GLuint old[] = {positions_, normals_, vectors_, indices_};
  glDeleteBuffers(4, old);
  glBindVertexArray(mesh_vao_);
  positions_ = upload(GL_ARRAY_BUFFER, positions.data(), positions.size() * 4, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  normals_ = upload(GL_ARRAY_BUFFER, normals.data(), normals.size() * 4, GL_STATIC_DRAW);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  const std::vector<float> zero(positions.size(), 0.0f);
  vectors_ = upload(GL_ARRAY_BUFFER, zero.data(), zero.size() * 4, GL_DYNAMIC_DRAW);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(2);
  indices_ = upload(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * 4, GL_STATIC_DRAW);
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(indices.size());
  bbox_min_ = mesh.bboxMin();
  bbox_max_ = mesh.bboxMax();
  centre_ = 0.5 * (mesh.bboxMin() + mesh.bboxMax());
  radius_ = 1e-12;
  for (const Vec3& p : mesh.positions()) radius_ = std::max(radius_, (p - centre_).norm());
  has_field_ = false;
  geometry_stale_ = true;
}

void MeshRenderer::setField(const VectorField& designed) {
  // The flow follows the direction; only the field's zeros slow it
  // (render/display_field.hpp).
  const VectorField field = displayField(designed);
  const int n = field.size();
  std::vector<float> vectors(3 * static_cast<std::size_t>(n));
  std::vector<float> lengths;
  lengths.reserve(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const Vec3 w = field.valueWorld(v);
    for (int k = 0; k < 3; ++k) vectors[3 * v + k] = static_cast<float>(w[k]);
    if (w.norm() > 0) lengths.push_back(static_cast<float>(w.norm()));
  }
  glBindBuffer(GL_ARRAY_BUFFER, vectors_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vectors.size() * 4), vectors.data());
  median_ = 0.0f;
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    median_ = lengths[lengths.size() / 2];
  }
  has_field_ = median_ > 0;
  geometry_stale_ = true;
}

void MeshRenderer::setOverlay(MeshOverlay overlay) {
  overlay_data_ = std::move(overlay);
  overlay_stale_ = true;
}

void MeshRenderer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  const GLuint textures[] = {surface_, flow_[0], flow_[1]};
  glDeleteTextures(3, textures);
  glDeleteRenderbuffers(1, &depth_rb_);
  surface_ = makeTexture(GL_RGBA32F, width, height, GL_RGBA, GL_FLOAT, nullptr, GL_NEAREST);
  // (F, depth) = (0.5, no surface): the first step re-seeds everywhere.
  std::vector<float> start(2 * static_cast<std::size_t>(width) * height, 0.0f);
  for (std::size_t k = 0; k < start.size(); k += 2) start[k] = 0.5f;
  for (GLuint& t : flow_)
    t = makeTexture(GL_RG16F, width, height, GL_RG, GL_FLOAT, start.data(), GL_NEAREST);
  glGenRenderbuffers(1, &depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, geometry_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, surface_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("studio: the mesh view's geometry buffer is incomplete");
  current_ = 0;
  geometry_stale_ = true;
  overlay_stale_ = true;
}

void MeshRenderer::setCamera(const GlProgram& program, const Camera& c) const {
  const auto set3 = [&](const char* name, const Vec3& v) {
    glUniform3f(program.uniform(name), static_cast<float>(v.x()), static_cast<float>(v.y()),
                static_cast<float>(v.z()));
  };
  set3("eye", c.eye);
  set3("right", c.right);
  set3("up", c.up);
  set3("forward", c.forward);
  glUniform1f(program.uniform("focal"), static_cast<float>(c.focal));
  glUniform2f(program.uniform("viewport"), static_cast<float>(c.width),
              static_cast<float>(c.height));
  // Near and far planes about the bounding sphere (the eye may be inside it).
  const double mid = (centre_ - c.eye).dot(c.forward);
  const double far_z = std::max(mid + 1.05 * radius_, 1e-3 * radius_ * 2);
  const double near_z = std::max(mid - 1.05 * radius_, 1e-3 * radius_);
  glUniform1f(program.uniform("near_z"), static_cast<float>(near_z));
  glUniform1f(program.uniform("far_z"), static_cast<float>(far_z));
}

void MeshRenderer::geometryPass(const Camera& camera, const FlowSettings& s) {
  glBindFramebuffer(GL_FRAMEBUFFER, geometry_fbo_);
  glViewport(0, 0, width_, height_);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glUseProgram(geometry_.id());
  setCamera(geometry_, camera);
  glUniform1f(geometry_.uniform("slow"), std::max(1e-20f, s.slow_share * median_));
  // The key light from the upper left of the view (hatching's default light).
  const Vec3 key = (-camera.forward - 0.7 * camera.right + 0.7 * camera.up).normalized();
  glUniform3f(geometry_.uniform("key"), static_cast<float>(key.x()), static_cast<float>(key.y()),
              static_cast<float>(key.z()));
  glBindVertexArray(mesh_vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
}

void MeshRenderer::buildOverlay(const Camera& camera) {
  std::vector<OverlayVertex> vertices;
  const double near_z = 1e-3 * radius_;
  const auto vertex = [&](const Vec3& p, const Vec2& offset, const Rgb& c, float lx, float ly,
                          float shape) {
    OverlayVertex v{};
    for (int k = 0; k < 3; ++k) v.position[k] = static_cast<float>(p[k]);
    v.offset[0] = static_cast<float>(offset.x());
    v.offset[1] = static_cast<float>(offset.y());
    v.colour[0] = c.r;
    v.colour[1] = c.g;
    v.colour[2] = c.b;
    v.colour[3] = 1.0f;
    v.local[0] = lx;
    v.local[1] = ly;
    v.local[2] = shape;
    vertices.push_back(v);
  };
  for (const MeshOverlay::Line& line : overlay_data_.lines) {
    // Points closer than 1.5 pixels to the last one kept add nothing but
    // vertices: a separatrix of thousands of points is a few hundred segments.
    std::vector<Vec3> kept;
    Vec2 last_pixel(1e30, 1e30);
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      const Vec3& p = line.points[i];
      if (camera.depth(p) < near_z) {
        kept.push_back(p);  // the segments to it are dropped below
        last_pixel = Vec2(1e30, 1e30);
        continue;
      }
      const Vec2 pixel = camera.project(p);
      if ((pixel - last_pixel).norm() >= 1.5 || i + 1 == line.points.size()) {
        kept.push_back(p);
        last_pixel = pixel;
      }
    }
    for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
      const Vec3 &a = kept[i], &b = kept[i + 1];
      if (camera.depth(a) < near_z || camera.depth(b) < near_z) continue;
      Vec2 d = camera.project(b) - camera.project(a);
      d.y() = -d.y();  // GL rows count upwards
      if (d.norm() < 1e-9) continue;
      // Half a pixel longer at each end, so consecutive segments join.
      const Vec2 unit = d.normalized();
      const Vec2 along = 0.5 * unit, side = 0.5 * line.width * Vec2(-unit.y(), unit.x());
      const Vec2 pa[2] = {-along + side, -along - side}, pb[2] = {along + side, along - side};
      vertex(a, pa[0], line.colour, 0, 0, 0);
      vertex(a, pa[1], line.colour, 0, 0, 0);
      vertex(b, pb[0], line.colour, 0, 0, 0);
      vertex(a, pa[1], line.colour, 0, 0, 0);
      vertex(b, pb[1], line.colour, 0, 0, 0);
      vertex(b, pb[0], line.colour, 0, 0, 0);
    }
  }
  for (const MeshOverlay::Marker& m : overlay_data_.markers) {
    if (camera.depth(m.at) < near_z) continue;
    const float shape = m.shape == MeshOverlay::Shape::Disc  ? 1.0f
                        : m.shape == MeshOverlay::Shape::Box ? 2.0f
                                                             : 3.0f;
    const float r = m.radius;
    const float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners)
      vertex(m.at, Vec2(r * c[0], r * c[1]), m.colour, c[0], c[1], shape);
  }
  if (overlay_buffer_ == 0) glGenBuffers(1, &overlay_buffer_);
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(OverlayVertex)),
               vertices.data(), GL_DYNAMIC_DRAW);
  const GLsizei stride = sizeof(OverlayVertex);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(OverlayVertex, position)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(OverlayVertex, offset)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(OverlayVertex, colour)));
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(OverlayVertex, local)));
  for (GLuint k = 0; k < 4; ++k) glEnableVertexAttribArray(k);
  glBindVertexArray(0);
  overlay_vertices_ = static_cast<GLsizei>(vertices.size());
}

void MeshRenderer::drawOverlay(const Camera& camera, const Eigen::Vector2f& origin) {
  if (overlay_vertices_ == 0) return;
  glUseProgram(overlay_.id());
  setCamera(overlay_, camera);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, surface_);
  glUniform1i(overlay_.uniform("surface"), 0);
  glUniform1f(overlay_.uniform("tolerance"), kOverlayTolerance);
  glUniform2f(overlay_.uniform("origin"), origin.x(), origin.y());
  glBindVertexArray(overlay_vao_);
  glDrawArrays(GL_TRIANGLES, 0, overlay_vertices_);
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
}

Eigen::Vector4i MeshRenderer::screenBox(const Camera& camera) const {
  const Eigen::Vector4i all(0, 0, width_, height_);
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? bbox_max_.x() : bbox_min_.x(),
                      (k & 2) ? bbox_max_.y() : bbox_min_.y(),
                      (k & 4) ? bbox_max_.z() : bbox_min_.z());
    if (camera.depth(corner) <= 1e-3 * radius_) return all;  // the eye is inside the box
    const Vec2 p = camera.project(corner);
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, height_ - p.y());  // GL rows count upwards
    y1 = std::max(y1, height_ - p.y());
  }
  const auto clampTo = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi)));
  };
  return {clampTo(std::floor(x0) - 1, width_), clampTo(std::floor(y0) - 1, height_),
          clampTo(std::ceil(x1) + 1, width_), clampTo(std::ceil(y1) + 1, height_)};
}

void MeshRenderer::render(const Camera& camera, int frame, bool animated, const FlowSettings& s) {
  if (index_count_ == 0) return;
  resize(camera.width, camera.height);
  const float slow = s.slow_share * median_;
  if (geometry_stale_ || !sameCamera(camera, last_camera_) || s.step != last_step_ ||
      slow != last_slow_) {
    if (!sameCamera(camera, last_camera_)) overlay_stale_ = true;
    geometryPass(camera, s);
    box_ = screenBox(camera);
    last_camera_ = camera;
    last_step_ = s.step;
    last_slow_ = slow;
    geometry_stale_ = false;
  }
  if (overlay_stale_) {
    buildOverlay(camera);
    overlay_stale_ = false;
  }
  flowing_ = animated && has_field_;
  if (!flowing_) return;
  GLint previous_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  // Only the pixels the mesh's bounding box covers can hold the surface.
  glEnable(GL_SCISSOR_TEST);
  glScissor(box_[0], box_[1], box_[2] - box_[0], box_[3] - box_[1]);
  glViewport(0, 0, width_, height_);
  const int next = 1 - current_;
  glBindFramebuffer(GL_FRAMEBUFFER, flow_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, flow_[next], 0);
  glUseProgram(advect_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, flow_[current_]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, surface_);
  glUniform1i(advect_.uniform("previous"), 0);
  glUniform1i(advect_.uniform("surface"), 1);
  glUniform1f(advect_.uniform("step_px"), s.step);
  setFlowNoiseUniforms(advect_, frame, s);
  glUniform1f(advect_.uniform("tolerance"), kDepthTolerance);
  glBindVertexArray(quad_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glActiveTexture(GL_TEXTURE0);
  current_ = next;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
}

void MeshRenderer::draw(const Vec2& origin, int target_height, const FlowSettings& s) {
  if (width_ == 0 || index_count_ == 0) return;
  // GL counts rows from the bottom.
  const int x = static_cast<int>(std::lround(origin.x()));
  const int y = target_height - static_cast<int>(std::lround(origin.y())) - height_;
  const Eigen::Vector2f gl_origin(static_cast<float>(x), static_cast<float>(y));
  glViewport(x, y, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x + box_[0], y + box_[1], box_[2] - box_[0], box_[3] - box_[1]);
  glUseProgram(composite_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, flow_[current_]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, surface_);
  glUniform1i(composite_.uniform("flow"), 0);
  glUniform1i(composite_.uniform("surface"), 1);
  glUniform1i(composite_.uniform("animated"), flowing_ ? 1 : 0);
  glUniform1f(composite_.uniform("contrast"), s.contrast);
  glUniform2f(composite_.uniform("origin"), gl_origin.x(), gl_origin.y());
  glBindVertexArray(quad_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  drawOverlay(last_camera_, gl_origin);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace vfd::studio
