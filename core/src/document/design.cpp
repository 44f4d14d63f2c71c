#include "vfd/core/document/design.hpp"

namespace vfd {

const char* toString(Edit::Op op) {
  switch (op) {
    case Edit::Op::Rotate:
      return "rotate";
    case Edit::Op::Reflect:
      return "reflect";
    case Edit::Op::Smooth:
      return "smooth";
    case Edit::Op::Cancel:
      return "cancel";
    case Edit::Op::Move:
      return "move";
  }
  return "?";
}

const char* toString(Transport t) {
  switch (t) {
    case Transport::ShortestPath:
      return "shortest_path";
    case Transport::VectorHeat:
      return "vector_heat";
  }
  return "?";
}

const char* toString(Method m) {
  switch (m) {
    case Method::Paper:
      return "paper";
    case Method::Smoothest:
      return "smoothest";
  }
  return "?";
}

std::filesystem::path Design::resolvedPath() const {
  const std::filesystem::path p(domain.path);
  if (p.empty() || p.is_absolute()) return p;
  return base_dir / p;
}

}  // namespace vfd
