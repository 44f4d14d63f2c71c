#include "vfd/core/matrix_actions.hpp"

#include <cmath>
#include <string>

#include "vfd/core/elements.hpp"
#include "vfd/core/errors.hpp"

namespace vfd {

Mat2 rotationMatrix(double theta) { return rotation2(theta); }

Mat2 paperReflectionMatrix(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Mat2 F;
  F << c, -s, -s, -c;
  return F;
}

Mat2 mirrorMatrix(double axis) { return paperReflectionMatrix(-2.0 * axis); }

namespace {
bool isScaledRotation(const Mat2& M) {
  const double tol = 1e-12 * std::max(1.0, M.norm());
  return std::abs(M(0, 0) - M(1, 1)) <= tol && std::abs(M(0, 1) + M(1, 0)) <= tol;
}
}  // namespace

VectorField applyMatrix(const VectorField& field, const Mat2& M, const std::vector<int>& vertices) {
  const Mesh& mesh = field.mesh();
  if (!mesh.isPlanar() && !isScaledRotation(M))
    throw InvalidInputError(
        "matrix action: a matrix other than a scaled rotation needs a planar mesh (vertex frames "
        "of a surface are not correlated)");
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
  std::vector<int> all(field.size());
  for (int v = 0; v < field.size(); ++v) all[v] = v;
  return applyMatrix(field, M, all);
}

VectorField rotateField(const VectorField& field, double theta, const FaceRegion& region) {
  return applyMatrix(field, rotationMatrix(theta), regionVertices(field.mesh(), region));
}

VectorField reflectField(const VectorField& field, double axis, const FaceRegion& region) {
  if (!field.mesh().isPlanar())
    throw InvalidInputError("reflect: needs a plane/image domain (surface vertex frames are not "
                            "correlated)");
  return applyMatrix(field, mirrorMatrix(axis), regionVertices(field.mesh(), region));
}

double sourceRotationAngle(const Mat2& J) {
  const double div = J(0, 0) + J(1, 1);
  const double curl = J(1, 0) - J(0, 1);
  if (div == 0.0 && curl == 0.0) return 0.0;
  return std::atan2(-curl, div);
}

}  // namespace vfd
