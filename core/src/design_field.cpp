#include "vfd/core/design_field.hpp"

#include <cmath>
#include <sstream>

#include "vfd/core/errors.hpp"
#include "vfd/core/generators.hpp"
#include "vfd/core/parallel.hpp"

namespace vfd {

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
Frame planeFrame() { return frameFromNormal(Vec3(0, 0, -1)); }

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
  out.field = sampleBasisFields(std::move(mesh), out.frame, out.basis, options.threads);
  return out;
}

DesignedField buildDesignField(const Design& design, const DesignFieldOptions& options) {
  switch (design.domain.kind) {
    case Domain::Kind::Plane:
    case Domain::Kind::Image:
      return buildPlaneOrImage(design, options);
    case Domain::Kind::Mesh:
      // The surface module provides buildMeshDesignField(design, options) here.
      break;
  }
  throw InvalidInputError("domain.kind: mesh domains ('" + design.domain.path +
                          "') are not supported by this build (no surface module)");
}

}  // namespace vfd
