#include "vfd/studio/history.hpp"

#include <stdexcept>
#include <utility>

namespace vfd::studio {

History::History(std::string initial, std::size_t capacity) : capacity_(capacity) {
  entries_.push_back({std::move(initial), ""});
}

void History::push(std::string text, std::string label) {
  if (text == current()) return;
  entries_.resize(current_ + 1);  // drops the redo entries
  if (gesture_ && gesture_pushed_) {
    entries_[current_].text = std::move(text);
    return;
  }
  entries_.push_back({std::move(text), std::move(label)});
  ++current_;
  gesture_pushed_ = gesture_;
  if (entries_.size() > capacity_ + 1) {
    entries_.erase(entries_.begin());
    --current_;
  }
}

void History::beginGesture() {
  if (gesture_) return;
  gesture_ = true;
  gesture_pushed_ = false;
}

void History::endGesture() {
  gesture_ = false;
  gesture_pushed_ = false;
}

const std::string& History::undo() {
  if (!canUndo()) throw std::logic_error("History::undo: nothing to undo");
  endGesture();
  return entries_[--current_].text;
}

const std::string& History::redo() {
  if (!canRedo()) throw std::logic_error("History::redo: nothing to redo");
  endGesture();
  return entries_[++current_].text;
}

std::string History::undoLabel() const {
  return canUndo() ? entries_[current_].label : "";
}

std::string History::redoLabel() const {
  return canRedo() ? entries_[current_ + 1].label : "";
}

}  // namespace vfd::studio
