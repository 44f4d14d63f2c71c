#include "vfd/studio/action.hpp"

#include <memory>
#include <string>

#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd::studio {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

void checkIndex(int index, std::size_t count, const char* what) {
  if (index < 0 || static_cast<std::size_t>(index) >= count)
    throw EditError(std::string("there is no ") + what + " " + std::to_string(index) +
                    " (the document has " + std::to_string(count) + ")");
}

/// The document's own checks, as the command line would run them: the schema's
/// (through a JSON round trip) and, on a plane, the positions against the
/// rectangle (the planar builder's checks on a one-cell grid, so no field is
/// sampled). Rethrown as EditError: the change is refused, not the input.
void validate(const Design& d) {
  try {
    const Design checked = parseDesign(designToText(d), d.base_dir);
    if (checked.domain.kind == Domain::Kind::Plane) {
      const Vec2 size = checked.domain.size;
      auto cell = std::make_shared<const Mesh>(makePlaneGrid(size.x(), size.y(), 1, 1));
      DesignFieldOptions options;
      options.threads = 1;
      buildPlanarDesignField(checked, cell, size, options);
    }
  } catch (const InvalidInputError& e) {
    throw EditError(e.what());
  }
}

std::string elementName(const Design& d, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= d.elements.size())
    return "element " + std::to_string(index);
  return std::string(toString(d.elements[static_cast<std::size_t>(index)].type)) + " " +
         std::to_string(index);
}

}  // namespace

Design applyAction(const Design& design, const Action& action) {
  Design d = design;
  std::visit(Overloaded{
                 [&](const AddElement& a) { d.elements.push_back(a.element); },
                 [&](const SetElement& a) {
                   checkIndex(a.index, d.elements.size(), "element");
                   d.elements[static_cast<std::size_t>(a.index)] = a.element;
                 },
                 [&](const DeleteElement& a) {
                   checkIndex(a.index, d.elements.size(), "element");
                   d.elements.erase(d.elements.begin() + a.index);
                 },
                 [&](const AddEdit& a) { d.edits.push_back(a.edit); },
                 [&](const RemoveEdit& a) {
                   checkIndex(a.index, d.edits.size(), "edit");
                   d.edits.erase(d.edits.begin() + a.index);
                 },
                 [&](const SetDecay& a) { d.decay = a.decay; },
             },
             action);
  validate(d);
  return d;
}

std::string describe(const Design& before, const Action& action) {
  return std::visit(
      Overloaded{
          [&](const AddElement& a) { return std::string("add ") + toString(a.element.type); },
          [&](const SetElement& a) { return "change " + elementName(before, a.index); },
          [&](const DeleteElement& a) { return "delete " + elementName(before, a.index); },
          [&](const AddEdit& a) { return std::string("add ") + toString(a.edit.op) + " edit"; },
          [&](const RemoveEdit& a) { return "remove edit " + std::to_string(a.index); },
          [&](const SetDecay&) { return std::string("change the decay"); },
      },
      action);
}

}  // namespace vfd::studio
