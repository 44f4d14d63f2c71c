#pragma once
// Autosave: after every change the studio writes the document to a side file,
// so a crash or a killed process loses nothing. The side file is itself a
// design document (`vfd design` reads it) and lives beside the document, so
// relative photo and mesh paths resolve the same; an untitled document's
// lives in $XDG_STATE_HOME/vfd (default ~/.local/state/vfd).
#include <filesystem>
#include <optional>
#include <string>

namespace vfd::studio {

/// `<folder>/.<name>.autosave.json` for a document, or
/// `$XDG_STATE_HOME/vfd/untitled.autosave.json` when `document` is empty.
std::filesystem::path autosavePath(const std::filesystem::path& document);

/// Writes `text` to the side file atomically (creating the state folder of an
/// untitled document). Throws IoError.
void writeAutosave(const std::filesystem::path& document, const std::string& text);

/// The side file's text when it exists and differs from `document_text` (the
/// document as opened): what a crash left unsaved. Empty otherwise.
std::optional<std::string> pendingRestore(const std::filesystem::path& document,
                                          const std::string& document_text);

/// Removes the side file (after a save, or when the user discards it).
void discardAutosave(const std::filesystem::path& document);

}  // namespace vfd::studio
