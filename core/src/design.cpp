#include "vfd/core/design.hpp"

namespace vfd {

const char* toString(ElementType t) {
  switch (t) {
    case ElementType::Source: return "source";
    case ElementType::Sink: return "sink";
    case ElementType::Saddle: return "saddle";
    case ElementType::CwCenter: return "cw_center";
    case ElementType::CcwCenter: return "ccw_center";
    case ElementType::Regular: return "regular";
  }
  return "?";
}

const char* toString(Edit::Op op) {
  switch (op) {
    case Edit::Op::Rotate: return "rotate";
    case Edit::Op::Reflect: return "reflect";
    case Edit::Op::Smooth: return "smooth";
    case Edit::Op::Cancel: return "cancel";
    case Edit::Op::Move: return "move";
  }
  return "?";
}

std::filesystem::path Design::resolvedPath() const {
  const std::filesystem::path p(domain.path);
  if (p.empty() || p.is_absolute()) return p;
  return base_dir / p;
}

}  // namespace vfd
