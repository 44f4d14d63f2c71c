#pragma once
// One open document in the studio: the design, its undo history, its file,
// the selection, autosave and the analysis worker. The window layer turns
// every click into one call here, so everything the UI can do is scripted and
// tested without a window. UI thread only.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "vfd/core/document/design.hpp"
#include "vfd/studio/action.hpp"
#include "vfd/studio/analysis_worker.hpp"
#include "vfd/studio/document_file.hpp"
#include "vfd/studio/history.hpp"

namespace vfd::studio {

struct SessionOptions {
  /// Threads of the analysis (0 = all cores).
  int threads = 0;
  /// Write the autosave side file after every change.
  bool autosave = true;
};

class Session {
 public:
  /// A session on `design`; `file` is its document (empty: untitled).
  Session(Design design, std::filesystem::path file, SessionOptions options = {});
  /// Opens a document (loadDesign). Throws IoError / InvalidInputError.
  static Session open(const std::filesystem::path& file, SessionOptions options = {});

  /// Applies the action, records it for undo, autosaves and requests the
  /// analysis. Returns false when the action is refused; message() then says
  /// why and nothing changed.
  bool dispatch(const Action& action);
  /// A drag or slider movement: the dispatches between begin and end are one
  /// undo step.
  void beginGesture() { history_.beginGesture(); }
  /// A topological edit (paper §5): tried on the analysed field of the
  /// current document first (waiting for that analysis), and appended to the
  /// document only when it succeeds. Returns false when it fails; message()
  /// then holds the core's reason ("edits[2] (cancel): ...") and nothing changed.
  bool propose(const Edit& edit);
  void endGesture() { history_.endGesture(); }

  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  void undo();
  void redo();

  /// Replaces the document with `text` (a restored autosave) as one undoable
  /// change. Throws InvalidInputError when the text is not a valid document.
  void restore(const std::string& text);
  /// An autosave that holds changes the document lacks, for the window to
  /// offer (restore or discard); answerRestore settles it.
  void offerRestore(std::string text) { offered_restore_ = std::move(text); }
  const std::optional<std::string>& offeredRestore() const { return offered_restore_; }
  /// true: restore the offered text (one undoable change); false: remove the
  /// autosave file.
  void answerRestore(bool restore);

  /// Saves to the document's file (saveAs for an untitled one is the caller's
  /// choice of path). Removes the autosave side file. Throws IoError,
  /// InvalidInputError (untitled).
  void save();
  /// Saves to `file` and makes it the document's file (relative photo and
  /// mesh paths are rewritten so that they keep naming the same files).
  void saveAs(const std::filesystem::path& file);

  const Design& design() const { return design_; }
  const SessionOptions& options() const { return options_; }
  /// The canonical text of the current document (designToText).
  const std::string& text() const { return history_.current(); }
  const History& history() const { return history_; }
  const DocumentFile& file() const { return file_; }
  bool dirty() const { return file_.dirty(text()); }
  std::string windowTitle() const { return file_.windowTitle(text()); }
  /// The last refusal or failure ("" when the last change succeeded).
  const std::string& message() const { return message_; }
  void clearMessage() { message_.clear(); }

  /// Selected element (-1: none).
  int selectedElement() const { return selected_; }
  void selectElement(int index);

  /// Increases with every change of the document.
  std::uint64_t revision() const { return revision_; }
  /// The newest analysis (possibly of an older revision while one runs).
  std::shared_ptr<const Snapshot> snapshot() const { return worker_->latest(); }
  /// Blocks until the analysis of the current revision is done.
  void waitIdle() { worker_->waitIdle(); }
  bool analysing() const { return worker_->busy(); }

 private:
  void changed(const std::string& text, const std::string& label);
  void adopt(const std::string& text);

  SessionOptions options_;
  Design design_;
  History history_;
  DocumentFile file_;
  std::string message_;
  int selected_ = -1;
  std::optional<std::string> offered_restore_;
  std::uint64_t revision_ = 0;
  std::unique_ptr<AnalysisWorker> worker_;
};

}  // namespace vfd::studio
