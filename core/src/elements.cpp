#include "vfd/core/elements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfd {

Mat2 elementMatrix(ElementType type, double k) {
  Mat2 m;
  switch (type) {
    case ElementType::Source: m << k, 0, 0, k; break;
    case ElementType::Sink: m << -k, 0, 0, -k; break;
    case ElementType::Saddle: m << k, 0, 0, -k; break;
    case ElementType::CcwCenter: m << 0, -k, k, 0; break;
    case ElementType::CwCenter: m << 0, k, -k, 0; break;
    case ElementType::Regular: m.setZero(); break;
  }
  return m;
}

Mat2 rotation2(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat2 r;
  r << c, -s, s, c;
  return r;
}

Mat2 transformedElementMatrix(ElementType type, double strength, double rotation,
                              const Vec2& scale) {
  const Mat2 m = elementMatrix(type, strength);
  if (rotation == 0.0) return m * scale.asDiagonal();
  const Mat2 r = rotation2(rotation);
  return r * m * scale.asDiagonal() * r.transpose();
}

BasisField makeBasisField(const Element& element, const Vec2& center, const Vec2& vector,
                          double decay) {
  BasisField b;
  b.type = element.type;
  b.center = center;
  b.decay = decay;
  if (element.type == ElementType::Regular) {
    b.vector = element.rotation == 0.0 ? vector : Vec2(rotation2(element.rotation) * vector);
  } else {
    b.matrix = transformedElementMatrix(element.type, element.strength, element.rotation,
                                        element.scale);
  }
  return b;
}

Vec2 BasisField::operator()(const Vec2& p) const {
  const Vec2 d = p - center;
  return std::exp(-decay * d.squaredNorm()) * (matrix * d + vector);
}

Vec2 evaluateBasisFields(const std::vector<BasisField>& fields, const Vec2& p) {
  if (fields.empty()) return Vec2::Zero();
  double m = std::numeric_limits<double>::infinity();
  for (const auto& b : fields) m = std::min(m, b.decay * (p - b.center).squaredNorm());
  Vec2 v = Vec2::Zero();
  for (const auto& b : fields) {
    const Vec2 d = p - b.center;
    v += std::exp(m - b.decay * d.squaredNorm()) * (b.matrix * d + b.vector);
  }
  return std::exp(-std::min(m, kMaxDecayExponent)) * v;
}

}  // namespace vfd
