#pragma once
// The mesh view: Lambert shading with the field drawn as image based flow on
// the surface (IBFVS, van Wijk 2003), the equations of hatching/ibfv.hpp on
// the GPU.
// 1. Geometry pass (only when the camera, the view size or the field
//    changes): the mesh is rasterised with a depth buffer into a screen
//    buffer holding per pixel the advection offset d(x) (the surface field at
//    the visible point projected to the screen, Camera::projectVector, scaled
//    so that a vector facing the camera moves `step` pixels per frame and a
//    foreshortened one less; slowed below slow_share of the median length, so
//    singularities show no streaks), the Lambert shade and the eye depth.
// 2. Advection (every frame), ping-pong textures F at the view's size:
//      F_{t+1}(x) = (1 - alpha) F_t(x - step d(x)) + alpha N(x, t),
//    the previous frame sampled bilinearly from the corners on the same
//    surface only (covered, eye depth within depth_tolerance), so nothing
//    smears across a silhouette or in from the background; a pixel with no
//    such corner re-seeds (reads itself). F is 0 off the surface.
// 3. Composite: shade x contrast-stretched F; the background stays the clear
//    colour.
// 4. Overlays (singularities, separatrices, elements in the paper's
//    colours) are drawn over the composite and kept only where their eye
//    depth is within overlay tolerance of the surface's depth at that pixel:
//    what the surface hides is not drawn, and nothing is drawn off it.
#include <vector>

#include "gl/flow_renderer.hpp"
#include "gl/gl_api.hpp"
#include "gl/gl_program.hpp"
#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/mesh/mesh.hpp"
#include "vfd/render/rasterizer.hpp"
#include "vfd/render/rgb.hpp"

namespace vfd::studio {

/// What is drawn over the surface, in world coordinates.
struct MeshOverlay {
  enum class Shape { Disc, Box, Ring };
  struct Marker {
    Vec3 at = Vec3::Zero();
    Rgb colour{0.0f, 0.0f, 0.0f};
    float radius = 6.0f;  // window pixels
    Shape shape = Shape::Disc;
  };
  struct Line {
    std::vector<Vec3> points;
    Rgb colour{0.0f, 0.0f, 0.0f};
    float width = 2.0f;  // window pixels
  };
  std::vector<Line> lines;
  std::vector<Marker> markers;  // drawn after the lines, in order
};

class MeshRenderer {
 public:
  MeshRenderer();
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  /// The surface (positions, vertex normals, faces); resets the field.
  void setMesh(const Mesh& mesh);
  /// The field to show (on the mesh given to setMesh).
  void setField(const VectorField& field);
  bool hasField() const { return has_field_; }
  void setOverlay(MeshOverlay overlay);

  /// Prepares the view of `camera` (its width x height is the view's size)
  /// at frame `frame` in the renderer's own buffers: the geometry pass when
  /// something changed, one advection step when `animated`. Keeps the bound
  /// framebuffer.
  void render(const Camera& camera, int frame, bool animated, const FlowSettings& settings);
  /// Draws the surface (shading x flow) and the overlays of the last render
  /// into the bound framebuffer at the window rectangle at `origin` (the
  /// background is left as it is); `target_height` is the framebuffer's
  /// height (GL counts rows from the bottom).
  void draw(const Vec2& origin, int target_height, const FlowSettings& settings);

 private:
  void resize(int width, int height);
  void geometryPass(const Camera& camera, const FlowSettings& settings);
  void buildOverlay(const Camera& camera);
  void drawOverlay(const Camera& camera, const Eigen::Vector2f& origin);
  /// The pixels (x0, y0, x1, y1; GL rows upwards) the mesh's bounding box
  /// covers in the view of `camera`.
  Eigen::Vector4i screenBox(const Camera& camera) const;
  /// Sets the camera uniforms of `program` (eye, axes, focal, viewport,
  /// near and far planes about the mesh's bounding sphere).
  void setCamera(const GlProgram& program, const Camera& camera) const;

  GlProgram geometry_, advect_, composite_, overlay_;
  GLuint mesh_vao_ = 0, positions_ = 0, normals_ = 0, vectors_ = 0, indices_ = 0;
  GLsizei index_count_ = 0;
  GLuint quad_vao_ = 0;
  GLuint overlay_vao_ = 0, overlay_buffer_ = 0;
  GLsizei overlay_vertices_ = 0;
  // The screen buffers at the view's size.
  // surface_: per pixel (advection offset, shade, eye depth; 0: no surface).
  GLuint geometry_fbo_ = 0, depth_rb_ = 0, surface_ = 0;
  GLuint flow_fbo_ = 0, flow_[2] = {0, 0};
  int width_ = 0, height_ = 0, current_ = 0;
  bool has_field_ = false, geometry_stale_ = true, overlay_stale_ = true, flowing_ = false;
  float median_ = 1.0f;
  Vec3 centre_ = Vec3::Zero(), bbox_min_ = Vec3::Zero(), bbox_max_ = Vec3::Zero();
  Eigen::Vector4i box_ = Eigen::Vector4i::Zero();
  double radius_ = 1.0;
  MeshOverlay overlay_data_;
  Camera last_camera_;
  float last_step_ = 0.0f, last_slow_ = 0.0f;
};

}  // namespace vfd::studio
