#include "vfd/studio/session.hpp"

#include <exception>
#include <utility>

#include "vfd/core/document/design_io.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/studio/autosave.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;

Session::Session(Design design, fs::path file, SessionOptions options)
    : options_(options),
      design_(std::move(design)),
      history_(designToText(design_)),
      file_(std::move(file), history_.current()),
      worker_(std::make_unique<AnalysisWorker>(options.threads)) {
  // A document is clean when opened (even when its file is not in canonical
  // form: saving would only reformat it), and so is a new untitled one.
  worker_->submit(++revision_, design_, file_.path());
}

Session Session::open(const fs::path& file, SessionOptions options) {
  return Session(loadDesign(file), file, options);
}

bool Session::dispatch(const Action& action) {
  try {
    Design next = applyAction(design_, action);
    const std::string label = describe(design_, action);
    design_ = std::move(next);
    if (selected_ >= static_cast<int>(design_.elements.size())) selected_ = -1;
    changed(designToText(design_), label);
    return true;
  } catch (const Error& e) {
    message_ = e.what();
    return false;
  }
}

bool Session::propose(const Edit& edit) {
  worker_->waitIdle();
  const auto snapshot = worker_->latest();
  if (!snapshot || snapshot->revision != revision_ || !snapshot->run) {
    message_ = "cannot edit: the field of the document is not built" +
               (snapshot && !snapshot->error.empty() ? " (" + snapshot->error + ")" : "");
    return false;
  }
  // The options runDesign replays the document's edits with, so the edit
  // that succeeds here succeeds there.
  ApplyEditsOptions options;
  options.singularities.threads = options_.threads;
  const AppliedEdits tried = applyEdit(snapshot->run->designed.field, edit,
                                       static_cast<int>(design_.edits.size()), options);
  if (tried.results.empty() || !tried.results[0].ok) {
    message_ = tried.results.empty() ? "the edit was not applied" : tried.results[0].message;
    return false;
  }
  return dispatch(AddEdit{edit});
}

void Session::changed(const std::string& text, const std::string& label) {
  message_.clear();
  history_.push(text, label);
  if (options_.autosave) {
    try {
      writeAutosave(file_.path(), text);
    } catch (const Error& e) {
      message_ = std::string("autosave failed: ") + e.what();
    }
  }
  worker_->submit(++revision_, design_, file_.path());
}

void Session::adopt(const std::string& text) {
  design_ = parseDesign(text, design_.base_dir);
  if (selected_ >= static_cast<int>(design_.elements.size())) selected_ = -1;
  message_.clear();
  if (options_.autosave) {
    try {
      if (file_.dirty(text))
        writeAutosave(file_.path(), text);
      else
        discardAutosave(file_.path());
    } catch (const Error& e) {
      message_ = std::string("autosave failed: ") + e.what();
    }
  }
  worker_->submit(++revision_, design_, file_.path());
}

void Session::undo() {
  if (canUndo()) adopt(history_.undo());
}

void Session::redo() {
  if (canRedo()) adopt(history_.redo());
}

void Session::restore(const std::string& text) {
  Design restored = parseDesign(text, design_.base_dir);
  design_ = std::move(restored);
  selected_ = -1;
  changed(designToText(design_), "restore the autosave");
}

void Session::answerRestore(bool restore_it) {
  if (!offered_restore_) return;
  const std::string text = std::move(*offered_restore_);
  offered_restore_.reset();
  if (restore_it)
    restore(text);
  else
    discardAutosave(file_.path());
}

void Session::save() {
  if (file_.untitled()) throw InvalidInputError("an untitled document needs a file name (save as)");
  saveAs(file_.path());
}

void Session::saveAs(const fs::path& file) {
  saveDesign(design_, file);
  // Read back: base_dir becomes the new folder, and a relative photo or mesh
  // path is the one saveDesign rewrote (the text is unchanged otherwise).
  design_ = loadDesign(file);
  history_.push(designToText(design_), "save as " + file.filename().string());
  discardAutosave(file_.path());
  file_.saved(file, history_.current());
  discardAutosave(file);
  message_.clear();
}

void Session::selectElement(int index) {
  selected_ = (index >= 0 && index < static_cast<int>(design_.elements.size())) ? index : -1;
}

}  // namespace vfd::studio
