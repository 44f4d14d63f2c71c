#include "vfd/core/document/design_field.hpp"

#include <cmath>
#include <sstream>

#include "vfd/core/document/design_field_cache.hpp"
#include "vfd/core/field/smoothest_field.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

BasisField makeBasisField(const Element& element, const Vec2& center, const Vec2& vector,
                          double decay) {
  BasisField b;
  b.type = element.type;
  b.center = center;
  b.decay = decay;
  if (element.type == ElementType::Regular) {
    b.vector = element.rotation == 0.0 ? vector : Vec2(rotationMatrix(element.rotation) * vector);
  } else {
    b.matrix =
        transformedElementMatrix(element.type, element.strength, element.rotation, element.scale);
  }
  return b;
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string elementPath(size_t i, const char* key) {
  return "elements[" + std::to_string(i) + "]." + key;
}

void requirePositive(double v, size_t i, const char* key) {
  if (!std::isfinite(v) || !(v > 0))
    throw InvalidInputError(elementPath(i, key) + ": " + num(v) + " must be a positive number");
}

// The plane frame of makePlaneGrid domains: normal -z, e1 = +x, e2 = -y.
Frame planeFrame() {
  return frameFromNormal(Vec3(0, 0, -1));
}

Vec2 domainSize(const Design& design, const DesignFieldOptions& options) {
  const Domain& d = design.domain;
  if (d.kind == Domain::Kind::Plane) {
    if (!std::isfinite(d.size.x()) || !std::isfinite(d.size.y()) || !(d.size.x() > 0) ||
        !(d.size.y() > 0))
      throw InvalidInputError("domain.size: (" + num(d.size.x()) + ", " + num(d.size.y()) +
                              ") must be positive");
    return d.size;
  }
  if (!options.image_size)
    throw InvalidInputError("domain: image domain '" + d.path +
                            "' needs the photo's size (DesignFieldOptions::image_size)");
  const Vec2 s = options.image_size(design.resolvedPath());
  if (!(s.x() > 0) || !(s.y() > 0))
    throw InvalidInputError("domain.path: image '" + d.path + "' has size " + num(s.x()) + " x " +
                            num(s.y()));
  return s;
}

std::shared_ptr<const Mesh> planarDomainMesh(const Design& design, const Vec2& size) {
  const int res = design.domain.resolution;
  if (res < 1)
    throw InvalidInputError("domain.resolution: " + std::to_string(res) + " must be at least 1");
  const Eigen::Vector2i cells = planeCells(size.x(), size.y(), res);
  return std::make_shared<const Mesh>(makePlaneGrid(size.x(), size.y(), cells.x(), cells.y()));
}

SmoothestOptions smoothestOptionsOf(const Design& design, const DesignFieldOptions& options) {
  SmoothestOptions smooth;
  smooth.threads = options.threads;
  smooth.support_rings = design.smoothest.support_rings;
  if (smooth.support_rings < 0 || smooth.support_rings > kMaxSupportRings)
    throw InvalidInputError("smoothest.support_rings: " + std::to_string(smooth.support_rings) +
                            " must be 0 to " + std::to_string(kMaxSupportRings));
  return smooth;
}

// The smoothest field of the elements on `out.mesh`; records the blends.
void designSmoothest(DesignedField& out, const std::vector<SurfaceElement>& elements,
                     const Design& design, const DesignFieldOptions& options) {
  const SmoothestOptions smooth = smoothestOptionsOf(design, options);
  const SmoothestResult r =
      options.cache ? options.cache->smoothestDesigner(out.mesh, smooth).design(elements)
                    : SmoothestDesigner(out.mesh, smooth).design(elements);
  out.field = r.field;
  out.blend_dropped.clear();
  for (size_t i = 0; i < r.blend_dropped.size(); ++i)
    if (r.blend_dropped[i]) out.blend_dropped.push_back(static_cast<int>(i));
  out.max_blend_angle = r.max_blend_angle;
}

// A planar basis field (frame coordinates of `frame`) as a surface element of
// the plane mesh, in the tangent frame of the face it lies in.
SurfaceElement planarSurfaceElement(const Mesh& mesh, const Frame& frame, const BasisField& b) {
  SurfaceElement se;
  se.at = closestSurfacePoint(mesh, frame.toWorld(b.center));
  const Frame& face = mesh.faceFrame(se.at.face);
  Mat2 to_face;  // frame coordinates -> face frame coordinates
  to_face.col(0) = face.toLocal(frame.toWorld(Vec2(1, 0)));
  to_face.col(1) = face.toLocal(frame.toWorld(Vec2(0, 1)));
  se.regular = b.type == ElementType::Regular;
  se.matrix = to_face * b.matrix * to_face.transpose();
  se.vector = to_face * b.vector;
  se.decay = b.decay;
  return se;
}

DesignedField buildPlaneOrImage(const Design& design, const DesignFieldOptions& options) {
  const Vec2 size = domainSize(design, options);
  return buildPlanarDesignField(design, planarDomainMesh(design, size), size, options);
}

}  // namespace

double defaultDecay(double diagonal) {
  return diagonal > 0 ? 16.0 / (diagonal * diagonal) : 0.0;
}

VectorField sampleBasisFields(std::shared_ptr<const Mesh> mesh, const Frame& frame,
                              const std::vector<BasisField>& basis, int threads) {
  std::vector<Vec2> values(mesh->numVertices(), Vec2::Zero());
  if (!basis.empty()) {
    const Mesh& m = *mesh;
    parallelChunks(m.numVertices(), threads, [&](long long b, long long e, int) {
      for (long long v = b; v < e; ++v) {
        const int vi = static_cast<int>(v);
        const Vec2 w = evaluateBasisFields(basis, frame.toLocal(m.position(vi)));
        values[vi] = m.vertexFrame(vi).toLocal(frame.toWorld(w));
      }
    });
  }
  return VectorField(std::move(mesh), std::move(values));
}

DesignedField buildPlanarDesignField(const Design& design, std::shared_ptr<const Mesh> mesh,
                                     const Vec2& size, const DesignFieldOptions& options) {
  DesignedField out;
  out.size = size;
  out.frame = planeFrame();
  if (design.decay && (!std::isfinite(*design.decay) || !(*design.decay > 0)))
    throw InvalidInputError("decay: " + num(*design.decay) + " must be a positive number");
  out.decay = design.decay ? *design.decay : defaultDecay(size.norm());
  const char* what = design.domain.kind == Domain::Kind::Image ? "image" : "plane";
  for (size_t i = 0; i < design.elements.size(); ++i) {
    const Element& el = design.elements[i];
    const Vec3& at = el.at;
    if (!at.allFinite() || at.x() < 0 || at.y() < 0 || at.x() > size.x() || at.y() > size.y())
      throw InvalidInputError(elementPath(i, "at") + ": (" + num(at.x()) + ", " + num(at.y()) +
                              ") is outside the " + num(size.x()) + " x " + num(size.y()) + " " +
                              what);
    if (!std::isfinite(el.rotation))
      throw InvalidInputError(elementPath(i, "rotation") + ": " + num(el.rotation) +
                              " is not a finite number");
    if (el.decay) requirePositive(*el.decay, i, "decay");
    if (el.type == ElementType::Regular) {
      const Vec2 v = el.vector.head<2>();
      if (!v.allFinite() || v.squaredNorm() == 0.0)
        throw InvalidInputError(elementPath(i, "vector") + ": (" + num(v.x()) + ", " + num(v.y()) +
                                ") must be a non-zero finite vector");
    } else {
      requirePositive(el.strength, i, "strength");
      requirePositive(el.scale.x(), i, "scale[0]");
      requirePositive(el.scale.y(), i, "scale[1]");
    }
    const Vec2 center = out.frame.toLocal(Vec3(at.x(), at.y(), 0.0));
    const Vec2 vec = out.frame.toLocal(Vec3(el.vector.x(), el.vector.y(), 0.0));
    out.basis.push_back(makeBasisField(el, center, vec, el.decay ? *el.decay : out.decay));
  }
  out.mesh = mesh;
  if (design.method == Method::Smoothest) {
    std::vector<SurfaceElement> elements;
    for (const BasisField& b : out.basis)
      elements.push_back(planarSurfaceElement(*mesh, out.frame, b));
    designSmoothest(out, elements, design, options);
    return out;
  }
  out.field = sampleBasisFields(std::move(mesh), out.frame, out.basis, options.threads);
  return out;
}

// ---- mesh domains (surface module): load, subdivide, snap, sum the surface
// basis fields (paper §6.1).

std::shared_ptr<const Mesh> loadDomainMesh(const Design& design) {
  if (design.domain.subdivide < 0)
    throw InvalidInputError("domain.subdivide: " + std::to_string(design.domain.subdivide) +
                            " must be 0 or more");
  MeshLoadResult loaded = loadMesh(design.resolvedPath());
  if (design.domain.subdivide == 0) return std::make_shared<const Mesh>(std::move(loaded.mesh));
  return std::make_shared<const Mesh>(subdivide(loaded.mesh, design.domain.subdivide).mesh);
}

DesignedField buildMeshDesignField(const Design& design, std::shared_ptr<const Mesh> mesh,
                                   const DesignFieldOptions& options) {
  if (!mesh) throw InvalidInputError("mesh design field: null mesh");
  const Mesh& m = *mesh;
  DesignedField out;
  if (design.decay && (!std::isfinite(*design.decay) || !(*design.decay > 0)))
    throw InvalidInputError("decay: " + num(*design.decay) + " must be a positive number");
  out.decay = design.decay ? *design.decay : defaultDecay(m.bboxDiagonal());
  std::vector<SurfaceElement> elements;
  for (size_t i = 0; i < design.elements.size(); ++i) {
    const Element& el = design.elements[i];
    if (!el.at.allFinite())
      throw InvalidInputError(elementPath(i, "at") + ": (" + num(el.at.x()) + ", " +
                              num(el.at.y()) + ", " + num(el.at.z()) + ") is not a finite point");
    if (!std::isfinite(el.rotation))
      throw InvalidInputError(elementPath(i, "rotation") + ": " + num(el.rotation) +
                              " is not a finite number");
    if (el.decay) requirePositive(*el.decay, i, "decay");
    SurfaceElement se;
    se.at = closestSurfacePoint(m, el.at);
    se.decay = el.decay ? *el.decay : out.decay;
    Vec2 vec = Vec2::Zero();
    if (el.type == ElementType::Regular) {
      if (!el.vector.allFinite() || el.vector.squaredNorm() == 0.0)
        throw InvalidInputError(elementPath(i, "vector") + ": must be a non-zero finite vector");
      vec = projectToFace(m, se.at.face, el.vector);
      if (!(vec.norm() > 1e-9 * el.vector.norm()))
        throw InvalidInputError(elementPath(i, "vector") + ": (" + num(el.vector.x()) + ", " +
                                num(el.vector.y()) + ", " + num(el.vector.z()) +
                                ") is normal to the surface at the element (no tangent part)");
    } else {
      requirePositive(el.strength, i, "strength");
      requirePositive(el.scale.x(), i, "scale[0]");
      requirePositive(el.scale.y(), i, "scale[1]");
    }
    // The element's matrix and (rotated) vector in the tangent frame at its
    // point, exactly as on the plane.
    const BasisField b = makeBasisField(el, Vec2::Zero(), vec, se.decay);
    se.regular = el.type == ElementType::Regular;
    se.matrix = b.matrix;
    se.vector = b.vector;
    elements.push_back(se);
  }
  out.mesh = mesh;
  out.frame = Frame{};
  out.size = Vec2::Zero();
  if (design.method == Method::Smoothest) {
    designSmoothest(out, elements, design, options);
    return out;
  }
  PolarMapOptions polar = options.polar_map;
  if (design.transport)
    polar.method = *design.transport == Transport::VectorHeat ? PolarMapMethod::VectorHeat
                                                              : PolarMapMethod::TwoRegion;
  if (polar.threads == 0) polar.threads = options.threads;  // the caller's budget
  if (options.cache) {
    std::vector<SurfacePoint> points;
    for (const SurfaceElement& e : elements) points.push_back(e.at);
    out.field = surfaceDesignField(mesh, options.cache->polarMaps(mesh, polar, points), elements,
                                   polar.threads);
    return out;
  }
  PolarMapper mapper(mesh, polar);
  out.field = surfaceDesignField(mapper, elements);
  return out;
}

DesignedField buildDesignField(const Design& design, const DesignFieldOptions& options) {
  switch (design.domain.kind) {
    case Domain::Kind::Plane:
    case Domain::Kind::Image:
      return buildPlaneOrImage(design, options);
    case Domain::Kind::Mesh:
      return buildMeshDesignField(design, loadDomainMesh(design), options);
  }
  throw InvalidInputError("domain.kind: unknown domain kind");
}

}  // namespace vfd
