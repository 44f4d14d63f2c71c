#pragma once
// The undo stack of the studio. It stores canonical document texts
// (designToText), not diffs, so undoing restores the earlier document byte for
// byte, and "unsaved" is a string comparison.
#include <cstddef>
#include <string>
#include <vector>

namespace vfd::studio {

class History {
 public:
  /// Starts with one entry, the opened document's text. `capacity` bounds the
  /// number of undo steps kept (the oldest are dropped).
  explicit History(std::string initial, std::size_t capacity = 500);

  /// Records a new current document. Drops the redo entries. Inside a gesture
  /// the second and later pushes replace the gesture's entry, so one drag or
  /// one slider movement is one undo step. A text equal to the current one is
  /// not recorded.
  void push(std::string text, std::string label);
  /// Opens a gesture (nesting is not supported: a second begin is ignored).
  void beginGesture();
  void endGesture();
  bool inGesture() const { return gesture_; }

  bool canUndo() const { return current_ > 0; }
  bool canRedo() const { return current_ + 1 < entries_.size(); }
  /// Moves one step back/forward and returns the text to restore. Throws
  /// std::logic_error when there is nothing to undo/redo.
  const std::string& undo();
  const std::string& redo();

  const std::string& current() const { return entries_[current_].text; }
  /// Label of the step undo() would revert / redo() would replay ("" if none).
  std::string undoLabel() const;
  std::string redoLabel() const;
  /// Entries held (the initial one included).
  std::size_t size() const { return entries_.size(); }
  std::size_t position() const { return current_; }

 private:
  struct Entry {
    std::string text;
    std::string label;
  };
  std::vector<Entry> entries_;
  std::size_t current_ = 0;
  std::size_t capacity_ = 500;
  bool gesture_ = false;
  bool gesture_pushed_ = false;
};

}  // namespace vfd::studio
