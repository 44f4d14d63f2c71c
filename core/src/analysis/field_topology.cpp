#include "vfd/core/analysis/field_topology.hpp"

namespace vfd {

const char* toString(SingularityType t) {
  switch (t) {
    case SingularityType::Source:
      return "source";
    case SingularityType::Sink:
      return "sink";
    case SingularityType::Saddle:
      return "saddle";
    case SingularityType::CwCenter:
      return "cw_center";
    case SingularityType::CcwCenter:
      return "ccw_center";
    case SingularityType::RepellingFocus:
      return "repelling_focus";
    case SingularityType::AttractingFocus:
      return "attracting_focus";
    case SingularityType::Degenerate:
      return "degenerate";
  }
  return "?";
}

ConleyClass conleyClass(SingularityType t) {
  switch (t) {
    case SingularityType::Source:
    case SingularityType::RepellingFocus:
      return ConleyClass::Repeller;
    case SingularityType::Sink:
    case SingularityType::AttractingFocus:
      return ConleyClass::Attractor;
    case SingularityType::Saddle:
      return ConleyClass::Saddle;
    case SingularityType::CwCenter:
    case SingularityType::CcwCenter:
      return ConleyClass::Rotation;
    case SingularityType::Degenerate:
      return ConleyClass::Degenerate;
  }
  return ConleyClass::Degenerate;
}

const char* toString(ConleyClass c) {
  switch (c) {
    case ConleyClass::Repeller:
      return "repeller";
    case ConleyClass::Attractor:
      return "attractor";
    case ConleyClass::Saddle:
      return "saddle";
    case ConleyClass::Rotation:
      return "rotation";
    case ConleyClass::Degenerate:
      return "degenerate";
  }
  return "?";
}

}  // namespace vfd
