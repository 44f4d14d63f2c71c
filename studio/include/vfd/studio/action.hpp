#pragma once
// A change of the design document, as the studio's UI makes it. Every change
// the window offers is one Action applied through Session::dispatch, so a
// scripted sequence of actions exercises exactly what clicks do.
#include <optional>
#include <string>
#include <variant>

#include "vfd/core/document/design.hpp"

namespace vfd::studio {

struct AddElement {
  Element element;
};
/// Replaces element `index` (a drag, a rotation, a scale, a new strength...).
struct SetElement {
  int index = 0;
  Element element;
};
struct DeleteElement {
  int index = 0;
};
/// Appends a topological edit (paper §5) to the document's edit list.
struct AddEdit {
  Edit edit;
};
struct RemoveEdit {
  int index = 0;
};
/// The document-wide decay (empty: the default 16 / D^2).
struct SetDecay {
  std::optional<double> decay;
};

using Action = std::variant<AddElement, SetElement, DeleteElement, AddEdit, RemoveEdit, SetDecay>;

/// The design after the action. Pure: `design` is not changed. Throws
/// EditError with a one-line reason (an index out of range, a value the
/// document rejects: the message names its JSON path as the CLI does, e.g.
/// "elements[3].strength: ..."). Positions are checked against the domain
/// where that needs no file (plane domains).
Design applyAction(const Design& design, const Action& action);

/// A short label for the undo list: "add source", "change sink 2",
/// "delete saddle 1", "add cancel edit".
std::string describe(const Design& before, const Action& action);

}  // namespace vfd::studio
