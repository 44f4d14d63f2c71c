#include "vfd/core/editing/matrix_actions.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "vfd/core/geodesics/vector_heat.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

Mat2 paperReflectionMatrix(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Mat2 F;
  F << c, -s, -s, -c;
  return F;
}

Mat2 mirrorMatrix(double axis) {
  return paperReflectionMatrix(-2.0 * axis);
}

namespace {
bool isScaledRotation(const Mat2& M) {
  const double tol = 1e-12 * std::max(1.0, M.norm());
  return std::abs(M(0, 0) - M(1, 1)) <= tol && std::abs(M(0, 1) + M(1, 0)) <= tol;
}

void checkMatrixFor(const Mesh& mesh, const Mat2& M) {
  if (!mesh.isPlanar() && !isScaledRotation(M))
    throw InvalidInputError(
        "matrix action: a matrix other than a scaled rotation needs a planar mesh (vertex frames "
        "of a surface are not correlated)");
}
}  // namespace

VectorField applyMatrix(const VectorField& field, const Mat2& M, const std::vector<int>& vertices) {
  const Mesh& mesh = field.mesh();
  checkMatrixFor(mesh, M);
  VectorField out = field;
  for (int v : vertices) {
    if (v < 0 || v >= mesh.numVertices())
      throw InvalidInputError("matrix action: vertex " + std::to_string(v) + " is not in [0, " +
                              std::to_string(mesh.numVertices()) + ")");
    out.setValue(v, M * field.value(v));
  }
  return out;
}

VectorField applyMatrix(const VectorField& field, const Mat2& M) {
  checkMatrixFor(field.mesh(), M);
  VectorField out = field;
  for (int v = 0; v < field.size(); ++v) out.setValue(v, M * field.value(v));
  return out;
}

VectorField rotateField(const VectorField& field, double theta, const FaceRegion& region) {
  return applyMatrix(field, rotationMatrix(theta), regionVertices(field.mesh(), region));
}

SurfacePoint regionCenter(const Mesh& mesh, const FaceRegion& region) {
  if (region.empty()) throw InvalidInputError("region center: the region holds no face");
  Vec3 mean = Vec3::Zero();
  double area = 0;
  for (int f : region.faces()) {
    const auto& t = mesh.face(f);
    const Vec3 c = (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
    const double a = mesh.faceArea(f);
    mean += a * c;
    area += a;
  }
  mean = area > 0 ? Vec3(mean / area) : mesh.position(mesh.face(region.faces()[0])[0]);
  SurfacePoint best{region.faces()[0]};
  double bd = std::numeric_limits<double>::infinity();
  for (int f : region.faces()) {
    const SurfacePoint p{f};
    const double d = (p.position(mesh) - mean).squaredNorm();
    if (d < bd) {
      bd = d;
      best = p;
    }
  }
  return best;
}

VectorField reflectField(const VectorField& field, double axis, const FaceRegion& region) {
  const Mesh& mesh = field.mesh();
  if (mesh.isPlanar()) return applyMatrix(field, mirrorMatrix(axis), regionVertices(mesh, region));
  if (!regionTopology(mesh, region).simplyConnected())
    throw InvalidInputError(
        "reflect: on a curved mesh the region must be a disk (one "
        "simply connected piece), not the whole surface or a ring");
  // The axis lives in the center's face frame and is carried to every vertex
  // by parallel transport (vector heat method): vertex v mirrors across the
  // line at axis + transport[v] in its own frame.
  const VectorHeat heat(field.meshPtr());
  const std::vector<double> transport = heat.transport(regionCenter(mesh, region));
  VectorField out = field;
  for (int v : regionVertices(mesh, region))
    out.setValue(v, mirrorMatrix(axis + transport[v]) * field.value(v));
  return out;
}

double sourceRotationAngle(const Mat2& J) {
  const double div = J(0, 0) + J(1, 1);
  const double curl = J(1, 0) - J(0, 1);
  if (div == 0.0 && curl == 0.0) return 0.0;
  return std::atan2(-curl, div);
}

}  // namespace vfd
